// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "densityDiffusion.H"
#include "error.H"
#include "FixedList.H"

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
    delta_(dict.getOrDefault<scalar>("delta", 0.1)),
    fadeFrom_(0),
    fadeTo_(0)
{
    if (delta_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'delta' must be non-negative, found " << delta_
            << exit(FatalIOError);
    }
    if (dict.found("surfaceFade"))
    {
        const FixedList<scalar, 2> fade(dict.get<FixedList<scalar, 2>>("surfaceFade"));
        if (!(fade[0] > 0 && fade[0] < fade[1] && fade[1] <= 1))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'surfaceFade' must be (G0 G1) with 0 < G0 < G1 <= 1"
                << " (kernel sums), found " << fade
                << exit(FatalIOError);
        }
        fadeFrom_ = fade[0];
        fadeTo_ = fade[1];
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::SPH::densityDiffusion::entries() const
{
    return wordList({"type", "delta", "surfaceFade"});
}


