/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::shape

Description
    Abstract base of the closed shapes that describe the regions of a
    particle set-up (sphPacking): a signed distance function d(x), negative
    inside, zero on the surface, positive outside, with its outward unit
    normal n(x) (the gradient of d; for a point off the surface, the normal
    at its nearest surface point).

    Primitive shapes (box, cylinder, sphere) have exact distances; triSurface
    (a closed STL/OBJ/... surface) the exact distance to the nearest triangle.
    Shapes combine as constructive solid geometry:

        union       d = min_k d_k
        difference  d = max(d_from, -min_k d_subtract_k)

    which is exact in sign everywhere, and a lower bound of the true distance
    inside (|d| never over-estimates the distance to the surface from within),
    exact near the surface away from creases.  That bound is what the packing
    uses to skip the geometry test of a particle far from its boundary.

    In 2D (dimension 2) the shapes live in the x-y plane: z is ignored, a
    box has no z extent, a cylinder is a circle and a sphere a circle too; a
    triSurface is cut by the plane z = z of the query point (give a body
    extruded through that plane).

Usage
    A 'shape' sub-dictionary of a region (see Foam::SPH::particlePacking):
    \verbatim
    shape
    {
        type    difference;     // box | cylinder | sphere | triSurface
                                // | union | difference
        from    { type box; min (0 0 0); max (1 0.6 0); }
        subtract
        {
            body { type cylinder; centre (0.5 0.3 0); radius 0.1; }
        }
    }
    \endverbatim

    \table
        Property | Description                        | Required | Default
        type     | shape name (run-time selected)     | yes |
    \endtable
    The entries of each shape are listed in its header; any other entry
    (a misspelled keyword) is a FatalIOError listing the valid ones, as is
    a word or a value where a shape dictionary is expected.  The members of
    a union or difference are named region.member in the messages.

SourceFiles
    shape.C
    shapeNew.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_shape_H
#define SPH_shape_H

#include "dictionary.H"
#include "autoPtr.H"
#include "boundBox.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class shape
{
protected:

    //- Name (the dictionary keyword, or the region's name)
    const word name_;

    //- Dimension of the run (2 or 3)
    const label dim_;

    //- Outward normal along x (fallback where the normal is undefined)
    static vector defaultNormal() { return vector(1, 0, 0); }

    //- Drop z in 2D
    point inPlane(const point& p) const
    {
        return dim_ == 2 ? point(p.x(), p.y(), 0) : p;
    }


public:

    //- Runtime type information
    TypeName("shape");

    declareRunTimeSelectionTable
    (
        autoPtr,
        shape,
        dictionary,
        (
            const word& name,
            const dictionary& dict,
            const label dim,
            const fileName& caseDir
        ),
        (name, dict, dim, caseDir)
    );


    // Constructors

        shape(const word& name, const dictionary& dict, const label dim);

        //- Select from the 'type' entry of dict; caseDir is where relative
        //  file names (triSurface) are looked up under constant/triSurface.
        //  An unknown name is a FatalIOError listing the valid names.
        static autoPtr<shape> New
        (
            const word& name,
            const dictionary& dict,
            const label dim,
            const fileName& caseDir
        );

        //- Every entry of dict as a shape (union members, ...), named
        //  parentName.keyword; FatalIOError naming dict when there is none
        //  or when an entry is not a sub-dictionary
        static PtrList<shape> NewList
        (
            const word& parentName,
            const dictionary& dict,
            const label dim,
            const fileName& caseDir
        );


    virtual ~shape() = default;


    // Member Functions

        const word& name() const { return name_; }

        label dim() const { return dim_; }

        //- Signed distance [m] (< 0 inside) and the outward unit normal n
        virtual scalar distance(const point& p, vector& n) const = 0;

        //- Signed distance [m] (< 0 inside)
        scalar distance(const point& p) const
        {
            vector n;
            return distance(p, n);
        }

        //- Is p strictly inside?
        virtual bool inside(const point& p) const
        {
            return distance(p) < 0;
        }

        //- Bounding box (z span ignored in 2D)
        virtual boundBox bounds() const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
