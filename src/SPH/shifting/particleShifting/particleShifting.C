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
    // delta-plus shifts the surface particles too (tangentially): its
    // close-pair repulsion is what keeps them from pairing up
    gammaSurface_
    (
        dict.getOrDefault<scalar>("gammaSurface", antiClustering ? 0 : 0.75)
    ),
    globalVelocity_(true),
    R_(antiClustering ? dict.getOrDefault<scalar>("R", 0.2) : 0),
    closePairRadius_
    (
        antiClustering ? dict.getOrDefault<scalar>("closePairRadius", 0.8) : 0
    )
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
    if (closePairRadius_ < 0 || closePairRadius_ >= 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'closePairRadius' must be in [0, 1) (a fraction of dx),"
            << " found " << closePairRadius_ << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::SPH::particleShifting::entries() const
{
    return wordList({"type", "A", "maxShift", "gammaInterior", "gammaSurface", "velocity"});
}


