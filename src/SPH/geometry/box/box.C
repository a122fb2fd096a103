// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "box.H"
#include "addToRunTimeSelectionTable.H"
#include "setupChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shapes
{
    defineTypeNameAndDebug(box, 0);
    addToRunTimeSelectionTable(shape, box, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::shapes::box::box
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const fileName&
)
:
    shape(name, dict, dim),
    min_
    (
        (setupChecks::checkEntries
        (
            dict, {"type", "min", "max", "corners"}, "box shape " + name
        ), dict.get<point>("min"))
    ),
    max_(dict.get<point>("max")),
    round_(false)
{
    const word corners(dict.getOrDefault<word>("corners", "sharp"));
    if (corners != "sharp" && corners != "round")
    {
        FatalIOErrorInFunction(dict)
            << "Box " << name << ": entry 'corners' must be sharp or round,"
            << " found " << corners << exit(FatalIOError);
    }
    round_ = (corners == "round");
    for (label d = 0; d < dim_; ++d)
    {
        if (!(max_[d] > min_[d]))
        {
            FatalIOErrorInFunction(dict)
                << "Box " << name << ": entry 'max' " << max_
                << " must exceed 'min' " << min_ << " in every direction"
                << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::SPH::shapes::box::distance
(
    const point& p,
    vector& n
) const
{
    vector q(Zero), out(Zero), sgn(Zero);
    scalar qMax = -GREAT;
    label kMax = 0;
    for (label d = 0; d < dim_; ++d)
    {
        const scalar c = 0.5*(min_[d] + max_[d]);
        const scalar r = p[d] - c;
        sgn[d] = r < 0 ? -1 : 1;
        q[d] = mag(r) - 0.5*(max_[d] - min_[d]);
        out[d] = q[d] > 0 ? q[d]*sgn[d] : 0;
        if (q[d] > qMax)
        {
            qMax = q[d];
            kMax = d;
        }
    }

    if (qMax > 0 && round_)
    {
        // Outside: distance to the nearest face, edge or corner
        const scalar o = mag(out);
        n = out/o;
        return o;
    }

    // Inside (or on the surface), or outside with sharp corners: the
    // nearest face plane
    n = Zero;
    n[kMax] = sgn[kMax];
    return qMax;
}


// ************************************************************************* //
