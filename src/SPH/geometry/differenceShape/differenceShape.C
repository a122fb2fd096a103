// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "differenceShape.H"
#include "addToRunTimeSelectionTable.H"
#include "setupChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shapes
{
    defineTypeNameAndDebug(differenceShape, 0);
    addToRunTimeSelectionTable(shape, differenceShape, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::shapes::differenceShape::differenceShape
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const fileName& caseDir
)
:
    shape(name, dict, dim),
    from_
    (
        (setupChecks::checkEntries
        (
            dict, {"type", "from", "subtract"}, "difference shape " + name
        ), shape::New
        (
            name + ".from", setupChecks::subDict(dict, "from"), dim, caseDir
        ))
    ),
    subtract_
    (
        shape::NewList
        (
            name, setupChecks::subDict(dict, "subtract"), dim, caseDir
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::SPH::shapes::differenceShape::distance
(
    const point& p,
    vector& n
) const
{
    scalar d = from_->distance(p, n);
    vector nk;
    for (const shape& s : subtract_)
    {
        const scalar dk = -s.distance(p, nk);
        if (dk > d)
        {
            d = dk;
            n = -nk;
        }
    }
    return d;
}


bool Foam::SPH::shapes::differenceShape::inside(const point& p) const
{
    if (!from_->inside(p)) return false;
    for (const shape& s : subtract_)
    {
        if (s.distance(p) <= 0) return false;
    }
    return true;
}


// ************************************************************************* //
