/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::shapes::differenceShape

Description
    A shape with others cut out of it:

        d = max(d_from, -min_k d_k)

    the normal that of the active term (reversed for a subtracted shape).
    Exact in sign; inside, |d| = min(depth in 'from', distance to the
    nearest subtracted shape), a lower bound of the true depth.

Usage
    \verbatim
    {
        type        difference;
        from        { type box; min (0 0 0); max (1 0.6 0); }
        subtract
        {
            body    { type cylinder; centre (0.5 0.3 0); radius 0.1; }
        }
    }
    \endverbatim

    \table
        Property | Description                                 | Required | Default
        from     | the shape cut from                          | yes |
        subtract | sub-dictionaries, the shapes cut out        | yes |
    \endtable

SourceFiles
    differenceShape.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_shapes_differenceShape_H
#define SPH_shapes_differenceShape_H

#include "shape.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shapes
{

class differenceShape
:
    public shape
{
    autoPtr<shape> from_;
    PtrList<shape> subtract_;

public:

    TypeName("difference");

    differenceShape
    (
        const word& name,
        const dictionary& dict,
        const label dim,
        const fileName& caseDir
    );

    virtual scalar distance(const point& p, vector& n) const;

    virtual bool inside(const point& p) const;

    virtual boundBox bounds() const { return from_->bounds(); }
};


} // End namespace shapes
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
