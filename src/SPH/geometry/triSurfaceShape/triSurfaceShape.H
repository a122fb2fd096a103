/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::shapes::triSurfaceShape

Description
    A closed triangulated surface read with OpenFOAM's triSurface (STL,
    OBJ, ... by the file extension) and searched with triSurfaceSearch (an
    octree of the triangles): d(x) = +-|x - x_s|, x_s the nearest surface
    point, negative where the octree's volume type is inside.

    An unreadable file (unknown extension, bytes that are not a surface)
    is a FatalIOError naming the shape, the entry 'file' and the file;
    the extensions read are those of triSurface::readTypes() (stl, stlb,
    obj, vtk, ... and the same with .gz).

    The surface is checked on reading: every edge must belong to exactly
    two triangles (closed and manifold) and the two must run through it in
    opposite directions (consistently oriented); otherwise FatalIOError
    with the number of open / non-manifold / misoriented edges.  A surface
    whose normals point inwards (negative enclosed volume) is flipped.

    Thread safety: the demand-driven data of OpenFOAM's triSurface and
    octree that inside() and distance() use (pointEdges, edgeFaces,
    faceNormals, the octree and its volume types, ...) are built in the
    constructor, so the queries are read-only and may be called from
    OpenMP loops.

    In 2D the query point keeps its z, so the surface is cut by that plane;
    the normal loses its z component.

Usage
    \verbatim
    { type triSurface; file "body.stl"; scale 0.001; }
    \endverbatim

    \table
        Property | Description                                | Required | Default
        file     | surface file; relative names are looked up in constant/triSurface of the case | yes |
        scale    | factor on the points (e.g. mm to m)         | no  | 1
    \endtable
    Any other entry is refused (FatalIOError listing these).

SourceFiles
    triSurfaceShape.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_shapes_triSurfaceShape_H
#define SPH_shapes_triSurfaceShape_H

#include "shape.H"
#include "triSurface.H"
#include "triSurfaceSearch.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shapes
{

class triSurfaceShape
:
    public shape
{
    fileName file_;
    autoPtr<triSurface> surf_;
    autoPtr<triSurfaceSearch> search_;
    boundBox bb_;
    scalar span2_;


    // Private Member Functions

        //- Read the surface; FatalIOError naming the shape, the entry
        //  'file' and the file when OpenFOAM's reader fails
        static triSurface* read
        (
            const fileName& file,
            const scalar scale,
            const word& name,
            const dictionary& dict
        );

        //- Build every demand-driven piece of the surface and of its
        //  octree that the queries use, so that they are read-only (and
        //  safe from several threads) afterwards
        void buildDemandDrivenData() const;


public:

    TypeName("triSurface");

    triSurfaceShape
    (
        const word& name,
        const dictionary& dict,
        const label dim,
        const fileName& caseDir
    );

    //- Check that surf is closed, manifold and consistently oriented
    //  (FatalIOError in dict otherwise); returns its enclosed volume
    static scalar checkClosed
    (
        const triSurface& surf,
        const fileName& file,
        const dictionary& dict
    );

    const triSurface& surface() const { return *surf_; }

    virtual scalar distance(const point& p, vector& n) const;

    virtual bool inside(const point& p) const;

    virtual boundBox bounds() const { return bb_; }
};


} // End namespace shapes
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
