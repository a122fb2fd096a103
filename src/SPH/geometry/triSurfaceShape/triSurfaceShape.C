#include "triSurfaceShape.H"
#include "addToRunTimeSelectionTable.H"
#include "volumeType.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shapes
{
    defineTypeNameAndDebug(triSurfaceShape, 0);
    addToRunTimeSelectionTable(shape, triSurfaceShape, dictionary);
}
}
}


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::scalar Foam::SPH::shapes::triSurfaceShape::checkClosed
(
    const triSurface& surf,
    const fileName& file,
    const dictionary& dict
)
{
    if (surf.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Surface " << file << " (entry 'file') has no triangles"
            << exit(FatalIOError);
    }

    const labelListList& edgeFaces = surf.edgeFaces();
    const edgeList& edges = surf.edges();
    const pointField& pts = surf.localPoints();
    const List<labelledTri>& faces = surf.localFaces();

    label nOpen = 0, nNonManifold = 0, nMisoriented = 0;
    forAll(edgeFaces, e)
    {
        const labelList& ef = edgeFaces[e];
        if (ef.size() < 2)
        {
            ++nOpen;
            continue;
        }
        if (ef.size() > 2)
        {
            ++nNonManifold;
            continue;
        }
        // The two triangles must run through the edge in opposite senses
        label forward = 0;
        for (const label fi : ef)
        {
            const labelledTri& f = faces[fi];
            for (label k = 0; k < 3; ++k)
            {
                if (f[k] == edges[e].start() && f[(k + 1) % 3] == edges[e].end())
                {
                    ++forward;
                }
            }
        }
        if (forward != 1) ++nMisoriented;
    }

    if (nOpen || nNonManifold || nMisoriented)
    {
        FatalIOErrorInFunction(dict)
            << "Surface " << file << " (entry 'file') is not a closed,"
            << " consistently oriented surface: of its " << edges.size()
            << " edges " << nOpen << " are open (one triangle), "
            << nNonManifold << " non-manifold (more than two triangles) and "
            << nMisoriented << " join triangles of opposite orientation."
            << nl << "An inside/outside test needs a closed surface."
            << exit(FatalIOError);
    }

    // Enclosed volume (divergence theorem): positive for outward normals
    scalar vol = 0;
    for (const labelledTri& f : faces)
    {
        vol += (pts[f[0]] & (pts[f[1]] ^ pts[f[2]]))/6.0;
    }
    return vol;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::shapes::triSurfaceShape::triSurfaceShape
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const fileName& caseDir
)
:
    shape(name, dict, dim),
    file_(dict.get<fileName>("file")),
    span2_(0)
{
    file_.expand();
    if (!file_.isAbsolute())
    {
        file_ = caseDir/"constant"/"triSurface"/file_;
    }
    if (!isFile(file_))
    {
        FatalIOErrorInFunction(dict)
            << "Shape " << name << ": surface file " << file_
            << " (entry 'file') not found" << exit(FatalIOError);
    }
    const scalar scale = dict.getOrDefault<scalar>("scale", 1);
    if (!(scale > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Shape " << name << ": entry 'scale' must be positive, found "
            << scale << exit(FatalIOError);
    }

    surf_.reset(new triSurface(file_, scale));

    const scalar vol = checkClosed(*surf_, file_, dict);
    if (vol < 0)
    {
        Info<< "Shape " << name << ": the normals of " << file_.name()
            << " point inwards; flipped" << endl;
        List<labelledTri> flipped(surf_());
        for (labelledTri& f : flipped)
        {
            f = labelledTri(f[0], f[2], f[1], f.region());
        }
        surf_.reset
        (
            new triSurface(flipped, surf_->patches(), surf_->points())
        );
    }

    search_.reset(new triSurfaceSearch(*surf_));
    bb_ = boundBox(surf_->localPoints());
    span2_ = magSqr(bb_.span())*1e4 + 1;

    // Build the octree and its cached volume types now: the queries below
    // are then read-only and safe from several threads
    (void)search_->tree().getVolumeType(bb_.centre());
    (void)surf_->faceNormals();

    Info<< "Shape " << name << ": " << file_.name() << ", "
        << surf_->size() << " triangles, volume " << mag(vol)
        << ", bounds " << bb_ << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::SPH::shapes::triSurfaceShape::inside(const point& p) const
{
    if (!bb_.contains(p)) return false;
    return search_->tree().getVolumeType(p) == volumeType::INSIDE;
}


Foam::scalar Foam::SPH::shapes::triSurfaceShape::distance
(
    const point& p,
    vector& n
) const
{
    const pointIndexHit hit = search_->tree().findNearest(p, span2_);
    if (!hit.hit())
    {
        n = defaultNormal();
        return GREAT;
    }
    const bool in = inside(p);
    vector r = p - hit.hitPoint();
    scalar rm = mag(r);
    if (rm > SMALL*mag(bb_.span()))
    {
        n = in ? -r/rm : r/rm;
    }
    else
    {
        n = surf_->faceNormals()[hit.index()];
    }
    if (dim_ == 2)
    {
        n.z() = 0;
        const scalar nm = mag(n);
        n = nm > VSMALL ? n/nm : defaultNormal();
    }
    return in ? -rm : rm;
}


// ************************************************************************* //
