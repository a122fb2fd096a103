// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "shape.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(shape, 0);
    defineRunTimeSelectionTable(shape, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::shape::shape
(
    const word& name,
    const dictionary& dict,
    const label dim
)
:
    name_(name),
    dim_(dim)
{
    if (dim != 2 && dim != 3)
    {
        FatalIOErrorInFunction(dict)
            << "Shape " << name << ": dimension must be 2 or 3, found " << dim
            << exit(FatalIOError);
    }
}


// ************************************************************************* //
