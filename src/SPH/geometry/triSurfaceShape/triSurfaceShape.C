// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "triSurfaceShape.H"
#include "addToRunTimeSelectionTable.H"
#include "volumeType.H"
#include "OSspecific.H"
#include "setupChecks.H"
#include <cmath>
#include <cctype>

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


Foam::triSurface* Foam::SPH::shapes::triSurfaceShape::read
(
    const fileName& file,
    const scalar scale,
    const word& name,
    const dictionary& dict
)
{
    // OpenFOAM's readers stop with a FatalError that names neither the
    // entry nor always the file (the STL lexer: "expected  but found ..."):
    // catch it and say which shape, entry and file it was
    const bool oldThrow = FatalError.throwExceptions();
    const bool oldIOThrow = FatalIOError.throwExceptions();
    triSurface* surf = nullptr;
    string reason;
    try
    {
        surf = new triSurface(file, scale);
    }
    catch (const Foam::error& err)
    {
        // The reader may quote the file's bytes: keep printable characters
        // and a line of at most 160 of them
        const std::string msg(err.message());
        std::string line;
        for (const char c : msg)
        {
            if (c == '\n')
            {
                if (!line.empty()) reason += line + "\n    ";
                line.clear();
            }
            else if (line.size() < 160)
            {
                line += (std::isprint(static_cast<unsigned char>(c)) ? c : '?');
            }
        }
        reason += line;
        if (reason.empty()) reason = "(no message)";
    }
    FatalError.throwExceptions(oldThrow);
    FatalIOError.throwExceptions(oldIOThrow);

    if (!surf)
    {
        FatalIOErrorInFunction(dict)
            << "Shape " << name << ": cannot read the surface file " << file
            << " (entry 'file'; read as '" << file.ext() << "' by the file"
            << " extension). The reader said:" << nl << "    "
            << reason.c_str() << exit(FatalIOError);
    }
    for (const point& p : surf->points())
    {
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
        {
            FatalIOErrorInFunction(dict)
                << "Shape " << name << ": the surface file " << file
                << " (entry 'file') has a point with non-finite coordinates"
                << exit(FatalIOError);
        }
    }
    return surf;
}


void Foam::SPH::shapes::triSurfaceShape::buildDemandDrivenData() const
{
    // OpenFOAM (v1912) builds these on first use, unguarded: two threads
    // that ask at once both build them and abort ("pointEdges already
    // calculated") or read a half-built list.  Used by the queries:
    //   findNearest (treeDataPrimitivePatch): points, faces;
    //   getVolumeType -> triSurfaceTools::surfaceSide / edgeSide:
    //     localFaces, localPoints (meshPoints), faceNormals, faceEdges,
    //     edges, edgeFaces, pointEdges;
    //   distance(): faceNormals.
    // The rest of PrimitivePatch's and triSurface's demand-driven data is
    // built too (cheap), so that no later change of the queries or of
    // OpenFOAM's internals reintroduces the race (all but localPointOrder,
    // which does not compile for labelledTri faces in v1912; nothing here
    // uses it).
    const triSurface& s = *surf_;
    (void)s.localFaces();
    (void)s.meshPoints();
    (void)s.meshPointMap();
    (void)s.localPoints();
    (void)s.edges();
    (void)s.faceFaces();
    (void)s.edgeFaces();
    (void)s.faceEdges();
    (void)s.pointEdges();
    (void)s.pointFaces();
    (void)s.boundaryPoints();
    (void)s.faceCentres();
    (void)s.faceAreas();
    (void)s.magFaceAreas();
    (void)s.faceNormals();
    (void)s.pointNormals();
    (void)s.sortedEdgeFaces();
    (void)s.edgeOwner();

    // The octree (triSurfaceSearch::tree()) and its cache of the volume
    // type of every octant (indexedOctree::getVolumeType fills it on its
    // first call)
    const indexedOctree<treeDataTriSurface>& tree = search_->tree();
    (void)tree.getVolumeType(bb_.centre());
    if (tree.nodeTypes().size() != 8*tree.nodes().size())
    {
        FatalErrorInFunction
            << "Shape " << name_ << ": the octree's volume types were not"
            << " built" << abort(FatalError);
    }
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
    setupChecks::checkEntries
    (
        dict, {"type", "file", "scale"}, "triSurface shape " + name
    );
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
    if (!triSurface::canRead(file_))
    {
        // (triSurface's own message lists an empty set in v1912)
        FatalIOErrorInFunction(dict)
            << "Shape " << name << ": surface file " << file_
            << " (entry 'file'): unknown extension '" << file_.ext()
            << "'. Supported extensions: "
            << flatOutput(triSurface::readTypes().sortedToc())
            << " (optionally followed by .gz)" << exit(FatalIOError);
    }
    const scalar scale = dict.getOrDefault<scalar>("scale", 1);
    if (!std::isfinite(scale) || !(scale > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Shape " << name << ": entry 'scale' must be positive, found "
            << scale << exit(FatalIOError);
    }

    surf_.reset(read(file_, scale, name, dict));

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

    // inside() and distance() are called from OpenMP loops: build every
    // demand-driven piece of data they use now, so that they only read
    buildDemandDrivenData();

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
