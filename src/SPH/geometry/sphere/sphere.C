// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "sphere.H"
#include "addToRunTimeSelectionTable.H"
#include "setupChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shapes
{
    defineTypeNameAndDebug(sphere, 0);
    addToRunTimeSelectionTable(shape, sphere, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::shapes::sphere::sphere
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const fileName&
)
:
    shape(name, dict, dim),
    centre_
    (
        (setupChecks::checkEntries
        (
            dict, {"type", "centre", "radius"}, "sphere shape " + name
        ), inPlane(dict.get<point>("centre")))
    ),
    radius_(dict.get<scalar>("radius"))
{
    if (!(radius_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Sphere " << name << ": entry 'radius' must be positive, found "
            << radius_ << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::SPH::shapes::sphere::distance
(
    const point& p,
    vector& n
) const
{
    const vector r = inPlane(p) - centre_;
    const scalar rm = mag(r);
    n = rm > VSMALL ? r/rm : defaultNormal();
    return rm - radius_;
}


Foam::boundBox Foam::SPH::shapes::sphere::bounds() const
{
    vector s(radius_, radius_, dim_ == 3 ? radius_ : 0);
    return boundBox(centre_ - s, centre_ + s);
}


// ************************************************************************* //
