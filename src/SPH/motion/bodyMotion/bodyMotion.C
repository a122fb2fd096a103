// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

#include "bodyMotion.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(bodyMotion, 0);
    defineRunTimeSelectionTable(bodyMotion, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::bodyMotion::bodyMotion
(
    const word& name,
    const dictionary& dict,
    const label dim
)
:
    name_(name),
    dict_(dict),
    dim_(dim)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::SPH::bodyMotion::entries() const
{
    return wordList({"type", "shape"});
}


// ************************************************************************* //
