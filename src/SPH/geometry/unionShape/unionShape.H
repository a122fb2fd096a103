/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::shapes::unionShape

Description
    Union of shapes: d = min_k d_k, the normal that of the nearest member.
    Exact in sign; inside, |d| is the largest depth in one member, a lower
    bound of the depth in the union (exact away from where members overlap).

Usage
    \verbatim
    {
        type    union;
        shapes
        {
            left    { type sphere; centre (0.3 0.5 0); radius 0.1; }
            right   { type box; min (0.5 0.4 0); max (0.7 0.6 0); }
        }
    }
    \endverbatim

    \table
        Property | Description                               | Required | Default
        shapes   | sub-dictionaries, one shape each          | yes |
    \endtable

SourceFiles
    unionShape.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_shapes_unionShape_H
#define SPH_shapes_unionShape_H

#include "shape.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shapes
{

class unionShape
:
    public shape
{
    PtrList<shape> shapes_;

public:

    TypeName("union");

    unionShape
    (
        const word& name,
        const dictionary& dict,
        const label dim,
        const fileName& caseDir
    );

    virtual scalar distance(const point& p, vector& n) const;

    virtual bool inside(const point& p) const;

    virtual boundBox bounds() const;
};


} // End namespace shapes
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
