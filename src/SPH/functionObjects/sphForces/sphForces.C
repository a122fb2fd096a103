// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "sphForces.H"
#include "addToRunTimeSelectionTable.H"
#include "IOmanip.H"
#include "vector2D.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphForces, 0);
    addToRunTimeSelectionTable(functionObject, sphForces, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::sphForces::writeFileHeader
(
    Ostream& os,
    const word& what
)
{
    writeHeader(os, what + " on the wall particles in a box (SPH)");
    if (sph().dim() == 2)
    {
        // The box spans every z in 2D
        writeHeaderValue(os, "min (x y)", vector2D(box_.min().x(), box_.min().y()));
        writeHeaderValue(os, "max (x y)", vector2D(box_.max().x(), box_.max().y()));
    }
    else
    {
        writeHeaderValue(os, "min", box_.min());
        writeHeaderValue(os, "max", box_.max());
    }
    writeHeaderValue(os, "CofR", CofR_);
    writeHeader(os, "");
    writeCommented(os, "Time");
    writeTabbed(os, "(total_x total_y total_z)");
    writeTabbed(os, "(pressure_x pressure_y pressure_z)");
    writeTabbed(os, "(viscous_x viscous_y viscous_z)");
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::sphForces::sphForces
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    sphFunctionObject(name, runTime, dict),
    box_(),
    CofR_(Zero)
{
    read(dict);
    writeStart();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::sphForces::read(const dictionary& dict)
{
    sphFunctionObject::read(dict);

    point lo(dict.get<point>("min"));
    point hi(dict.get<point>("max"));
    if (sph().dim() == 2)
    {
        lo.z() = -GREAT;
        hi.z() = GREAT;
    }
    for (direction d = 0; d < 3; ++d)
    {
        if (!(hi[d] >= lo[d]))
        {
            FatalIOErrorInFunction(dict)
                << "Entries 'min' " << lo << " and 'max' " << hi
                << ": max must not be below min" << exit(FatalIOError);
        }
    }
    box_ = boundBox(lo, hi);
    CofR_ = planar(dict.getOrDefault<point>("CofR", Zero));

    if (writeToFile())
    {
        forceFile_ = createFile("force");
        writeFileHeader(forceFile_(), "Force");
        momentFile_ = createFile("moment");
        writeFileHeader(momentFile_(), "Moment");
    }
    return true;
}


bool Foam::functionObjects::sphForces::write()
{
    vector Fp, Fv, Mp, Mv;
    const label n = sph().sampling().wallForce(box_, CofR_, Fp, Fv, Mp, Mv);

    if (writeToFile())
    {
        OFstream& fos = forceFile_();
        writeCurrentTime(fos);
        fos << tab << (Fp + Fv) << tab << Fp << tab << Fv << endl;

        OFstream& mos = momentFile_();
        writeCurrentTime(mos);
        mos << tab << (Mp + Mv) << tab << Mp << tab << Mv << endl;
    }

    if (log)
    {
        Info<< type() << ' ' << name() << " at " << time_.timeName()
            << ": " << n << " wall particles, force " << (Fp + Fv)
            << " (pressure " << Fp << ", viscous " << Fv << "), moment "
            << (Mp + Mv) << endl;
    }
    return true;
}


// ************************************************************************* //
