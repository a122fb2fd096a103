// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "particleShifting.H"
#include "error.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(particleShifting, 0);
    defineRunTimeSelectionTable(particleShifting, dictionary);
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::particleShifting::particleShifting
(
    const dictionary& dict,
    const scalar defaultA,
    const scalar defaultGammaSurface,
    const bool defaultConsistent
)
:
    dict_(dict),
    A_(dict.getOrDefault<scalar>("A", defaultA)),
    maxShift_(dict.getOrDefault<scalar>("maxShift", 0.1)),
    gammaInterior_
    (
        dict.getOrDefault<scalar>
        (
            "gammaInterior", freeSurface::kernelSumInterior
        )
    ),
    gammaSurface_
    (
        dict.getOrDefault<scalar>("gammaSurface", defaultGammaSurface)
    ),
    globalVelocity_(true),
    consistent_(dict.getOrDefault<bool>("consistent", defaultConsistent))
{
    const word vel(dict.getOrDefault<word>("velocity", "max"));
    if (vel != "max" && vel != "local")
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'velocity' must be max or local, found " << vel
            << exit(FatalIOError);
    }
    globalVelocity_ = (vel == "max");
    if (A_ < 0 || !(maxShift_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entries 'A' (>= 0) and 'maxShift' (> 0) out of range"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::SPH::particleShifting::entries() const
{
    return wordList({"type", "A", "maxShift", "gammaInterior", "gammaSurface", "velocity", "consistent"});
}


void Foam::SPH::particleShifting::shift
(
    particleSet<2>&,
    const shiftingStep&
) const
{}


void Foam::SPH::particleShifting::shift
(
    particleSet<3>&,
    const shiftingStep&
) const
{}
