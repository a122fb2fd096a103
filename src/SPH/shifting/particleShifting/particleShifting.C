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
    const bool antiClustering
)
:
    dict_(dict),
    A_(dict.getOrDefault<scalar>("A", defaultA)),
    maxShift_(dict.getOrDefault<scalar>("maxShift", 0.1)),
    gammaInterior_(dict.getOrDefault<scalar>("gammaInterior", 0.95)),
    gammaSurface_(dict.getOrDefault<scalar>("gammaSurface", 0.75)),
    globalVelocity_(true),
    R_(antiClustering ? dict.getOrDefault<scalar>("R", 0.2) : 0)
{
    const word vel(dict.getOrDefault<word>("velocity", "max"));
    if (vel != "max" && vel != "local")
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'velocity' must be max or local, found " << vel
            << exit(FatalIOError);
    }
    globalVelocity_ = (vel == "max");
    if (A_ < 0 || !(maxShift_ > 0) || R_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entries 'A' (>= 0), 'maxShift' (> 0) and 'R' (>= 0) out of"
            << " range" << exit(FatalIOError);
    }
}
