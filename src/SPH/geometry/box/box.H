/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::shapes::box

Description
    Axis-aligned box [min, max].  Exact signed distance: with
    q = |x - c| - s/2 per component (c the centre, s the size),

        d = |max(q, 0)| + min(max_k q_k, 0)

    (in 2D over x and y only: the box has no z extent).

Usage
    \verbatim
    { type box; min (0 0 0); max (1 0.6 0.4); }
    \endverbatim

    \table
        Property | Description               | Required | Default
        min      | lower corner [m]          | yes |
        max      | upper corner [m]          | yes |
    \endtable
    'max' must exceed 'min' in every direction of the run (FatalIOError).

SourceFiles
    box.C

\*---------------------------------------------------------------------------*/

#ifndef SPH_shapes_box_H
#define SPH_shapes_box_H

#include "shape.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shapes
{

class box
:
    public shape
{
    point min_, max_;

public:

    TypeName("box");

    box
    (
        const word& name,
        const dictionary& dict,
        const label dim,
        const fileName& caseDir
    );

    virtual scalar distance(const point& p, vector& n) const;

    virtual boundBox bounds() const { return boundBox(min_, max_); }
};


} // End namespace shapes
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
