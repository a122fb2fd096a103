// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "sphEnergy.H"
#include "addToRunTimeSelectionTable.H"
#include "IOmanip.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphEnergy, 0);
    addToRunTimeSelectionTable(functionObject, sphEnergy, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::sphEnergy::sphEnergy
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    sphFunctionObject(name, runTime, dict),
    potential0_(0),
    total0_(0)
{
    scalar K, P, I;
    sph().sampling().fluidEnergies(K, P, I);
    potential0_ = P;
    total0_ = K + I;

    read(dict);
    writeStart();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::sphEnergy::read(const dictionary& dict)
{
    sphFunctionObject::read(dict);

    if (writeToFile())
    {
        filePtr_ = createFile("energy");
        OFstream& os = file();
        writeHeader(os, "Energy budget of the fluid particles (SPH)");
        writeHeaderValue(os, "potential reference -sum m g.x", potential0_);
        writeHeaderValue(os, "total at the start", total0_);
        writeCommented(os, "Time");
        writeTabbed(os, "kinetic");
        writeTabbed(os, "potential");
        writeTabbed(os, "internal");
        writeTabbed(os, "total");
        writeTabbed(os, "dissipated");
        os  << endl;
    }
    return true;
}


bool Foam::functionObjects::sphEnergy::write()
{
    scalar K, P, I;
    sph().sampling().fluidEnergies(K, P, I);
    P -= potential0_;
    const scalar E = K + P + I;
    const scalar Dis = total0_ - E;

    if (writeToFile())
    {
        OFstream& os = file();
        writeCurrentTime(os);
        os  << tab << K << tab << P << tab << I << tab << E << tab << Dis
            << endl;
    }

    if (log)
    {
        Info<< type() << ' ' << name() << " at " << time_.timeName()
            << ": kinetic " << K << ", potential " << P << ", internal " << I
            << ", total " << E << ", dissipated " << Dis << endl;
    }
    return true;
}


// ************************************************************************* //
