// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "unionShape.H"
#include "addToRunTimeSelectionTable.H"
#include "setupChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shapes
{
    defineTypeNameAndDebug(unionShape, 0);
    addToRunTimeSelectionTable(shape, unionShape, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::shapes::unionShape::unionShape
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const fileName& caseDir
)
:
    shape(name, dict, dim),
    shapes_
    (
        (setupChecks::checkEntries
        (
            dict, {"type", "shapes"}, "union shape " + name
        ), shape::NewList
        (
            name, setupChecks::subDict(dict, "shapes"), dim, caseDir
        ))
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::SPH::shapes::unionShape::distance
(
    const point& p,
    vector& n
) const
{
    scalar d = GREAT;
    vector nk;
    for (const shape& s : shapes_)
    {
        const scalar dk = s.distance(p, nk);
        if (dk < d)
        {
            d = dk;
            n = nk;
        }
    }
    return d;
}


bool Foam::SPH::shapes::unionShape::inside(const point& p) const
{
    for (const shape& s : shapes_)
    {
        if (s.inside(p)) return true;
    }
    return false;
}


Foam::boundBox Foam::SPH::shapes::unionShape::bounds() const
{
    boundBox bb(boundBox::invertedBox);
    for (const shape& s : shapes_)
    {
        bb.add(s.bounds());
    }
    return bb;
}


// ************************************************************************* //
