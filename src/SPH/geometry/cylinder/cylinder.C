// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "cylinder.H"
#include "addToRunTimeSelectionTable.H"
#include "setupChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shapes
{
    defineTypeNameAndDebug(cylinder, 0);
    addToRunTimeSelectionTable(shape, cylinder, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::shapes::cylinder::cylinder
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const fileName&
)
:
    shape(name, dict, dim),
    p1_(Zero),
    p2_(Zero),
    axis_(0, 0, 1),
    length_(0),
    radius_
    (
        // 2D: a circle (centre); 3D: the axis from point1 to point2
        (setupChecks::checkEntries
        (
            dict,
            dim == 2
          ? wordList({"type", "centre", "radius"})
          : wordList({"type", "point1", "point2", "radius"}),
            "cylinder shape " + name + " (dimension " + Foam::name(dim) + ")"
        ), dict.get<scalar>("radius"))
    )
{
    if (!(radius_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Cylinder " << name << ": entry 'radius' must be positive,"
            << " found " << radius_ << exit(FatalIOError);
    }
    if (dim_ == 2)
    {
        p1_ = inPlane(dict.get<point>("centre"));
        p2_ = p1_;
    }
    else
    {
        p1_ = dict.get<point>("point1");
        p2_ = dict.get<point>("point2");
        length_ = mag(p2_ - p1_);
        if (!(length_ > 0))
        {
            FatalIOErrorInFunction(dict)
                << "Cylinder " << name << ": 'point1' and 'point2' coincide"
                << exit(FatalIOError);
        }
        axis_ = (p2_ - p1_)/length_;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::SPH::shapes::cylinder::distance
(
    const point& p,
    vector& n
) const
{
    if (dim_ == 2)
    {
        const vector r = inPlane(p) - p1_;
        const scalar rm = mag(r);
        n = rm > VSMALL ? r/rm : defaultNormal();
        return rm - radius_;
    }

    const vector s = p - p1_;
    const scalar t = s & axis_;
    const vector radial = s - t*axis_;
    const scalar rho = mag(radial);
    vector er;
    if (rho > VSMALL)
    {
        er = radial/rho;
    }
    else
    {
        // On the axis: any direction normal to it
        const vector t0 =
            mag(axis_.x()) < 0.9 ? vector(1, 0, 0) : vector(0, 1, 0);
        er = t0 - (t0 & axis_)*axis_;
        er /= mag(er);
    }
    const scalar ea = t > 0.5*length_ ? 1 : -1;

    const scalar dr = rho - radius_;
    const scalar da = mag(t - 0.5*length_) - 0.5*length_;

    if (dr > 0 && da > 0)
    {
        // Outside, nearest the rim
        const scalar o = std::sqrt(dr*dr + da*da);
        n = (dr*er + (da*ea)*axis_)/o;
        return o;
    }
    if (dr > da)
    {
        n = er;
        return dr;
    }
    n = ea*axis_;
    return da;
}


Foam::boundBox Foam::SPH::shapes::cylinder::bounds() const
{
    if (dim_ == 2)
    {
        const vector s(radius_, radius_, 0);
        return boundBox(p1_ - s, p1_ + s);
    }
    // Bound of the two end discs: radius r sqrt(1 - a_k^2) along k
    vector e;
    for (direction k = 0; k < 3; ++k)
    {
        e[k] = radius_*std::sqrt(max(1 - sqr(axis_[k]), 0.0));
    }
    boundBox bb(min(p1_, p2_) - e, max(p1_, p2_) + e);
    return bb;
}


// ************************************************************************* //
