// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

#include "sphOpenBoundaries.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphOpenBoundaries, 0);
    addToRunTimeSelectionTable(functionObject, sphOpenBoundaries, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::sphOpenBoundaries::sphOpenBoundaries
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    sphFunctionObject(name, runTime, dict),
    lastTime_(runTime.value())
{
    scalar domainMass;
    const auto bounds(sph().openBoundaries(domainMass));
    if (bounds.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Function object " << name << " (sphOpenBoundaries): the case"
            << " has no open boundaries (openBoundaries in"
            << " constant/sphProperties)" << exit(FatalIOError);
    }
    lastMass_.setSize(bounds.size());
    forAll(lastMass_, k) lastMass_[k] = bounds[k].massIn;
    read(dict);
    writeStart();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::sphOpenBoundaries::read(const dictionary& dict)
{
    sphFunctionObject::read(dict);

    if (writeToFile() && !file_)
    {
        scalar domainMass;
        const auto bounds(sph().openBoundaries(domainMass));
        file_ = createFile("openBoundaries");
        OFstream& os = file_();
        writeHeader(os, "Open boundaries: mass into the domain since the start, its rate, buffer particles");
        writeCommented(os, "Time");
        writeTabbed(os, "domainMass");
        for (const auto& b : bounds)
        {
            writeTabbed(os, b.name + "_massIn");
            writeTabbed(os, b.name + "_flux");
            writeTabbed(os, b.name + "_nBuffer");
        }
        os  << endl;
    }
    return true;
}


bool Foam::functionObjects::sphOpenBoundaries::write()
{
    scalar domainMass;
    const auto bounds(sph().openBoundaries(domainMass));
    const scalar t = time_.value();
    const scalar dt = t - lastTime_;
    if (writeToFile() && file_)
    {
        OFstream& os = file_();
        writeCurrentTime(os);
        os  << tab << domainMass;
        forAll(bounds, k)
        {
            const scalar flux =
                dt > 0 ? (bounds[k].massIn - lastMass_[k])/dt : 0;
            os  << tab << bounds[k].massIn << tab << flux << tab
                << bounds[k].nBuffer;
        }
        os  << endl;
    }
    if (log)
    {
        Info<< type() << ' ' << name() << " at " << time_.timeName()
            << ": domain mass " << domainMass;
        forAll(bounds, k)
        {
            Info<< ", " << bounds[k].name << " "
                << (dt > 0 ? (bounds[k].massIn - lastMass_[k])/dt : 0)
                << " kg/s";
        }
        Info<< endl;
    }
    forAll(bounds, k) lastMass_[k] = bounds[k].massIn;
    lastTime_ = t;
    return true;
}


// ************************************************************************* //
