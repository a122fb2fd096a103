// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "kernel.H"
#include "error.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(kernel, 0);
    defineRunTimeSelectionTable(kernel, dictionary);
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::kernel::kernel(const dictionary& dict, const label dim)
:
    dim_(dim),
    hdx_(dict.getOrDefault<scalar>("hdx", 2.0))
{
    if (dim_ != 2 && dim_ != 3)
    {
        FatalIOErrorInFunction(dict)
            << "dimension must be 2 or 3, not " << dim_
            << exit(FatalIOError);
    }
    if (!(hdx_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'hdx' must be positive, found " << hdx_
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::SPH::kernel::entries() const
{
    return wordList({"type", "hdx"});
}


