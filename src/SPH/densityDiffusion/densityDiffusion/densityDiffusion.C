#include "densityDiffusion.H"
#include "error.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(densityDiffusion, 0);
    defineRunTimeSelectionTable(densityDiffusion, dictionary);
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::densityDiffusion::densityDiffusion(const dictionary& dict)
:
    dict_(dict),
    delta_(dict.getOrDefault<scalar>("delta", 0.1))
{
    if (delta_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'delta' must be non-negative, found " << delta_
            << exit(FatalIOError);
    }
}
