/*---------------------------------------------------------------------------*\
Application
    sphSetParticles

Description
    Fills boxes on a regular lattice with fluid or wall particles and writes
    the start time directory of an sphFoam case
    (<startTime>/lagrangian/<cloudName>/: positions, U, rho, p, mass, type,
    origId).  The spacing dx, the dimension, rho0 and the equation of state
    come from constant/sphProperties, gravity from constant/g.

    Lattice points are origin + (i + 1/2) dx in each direction; a region
    takes the points strictly inside its box and outside its holes, so a
    wall region written as an outer box with the fluid box as hole puts the
    wall surface exactly half a spacing from both particle layers.  Masses
    are rho_i dx^D (initial volumes dx^D).  With 'hydrostatic yes' density
    and pressure follow p = rho0 |g| (H - s) (s the height against g, H the
    free surface), inverted through the equation of state; the particles
    above the free surface get p = 0.

Usage
    system/sphSetParticlesDict:
    \verbatim
    origin          (0 0 0);
    hydrostatic     yes;
    freeSurface     0.6;        // height of the free surface along -g
                                // (default: top of the fluid + dx/2)
    regions
    {
        tank
        {
            type    wall;
            min     (-0.04 -0.04 0);
            max     (1.65 1.0 0);
            holes   ( { min (0 0 0); max (1.61 2 0); } );
        }
        column
        {
            type    fluid;
            min     (0 0 0);
            max     (0.6 0.6 0);
            velocity { type uniform; U (0 0 0); }
            // or { type rotation; omega 1; centre (0.5 0.5 0); U (0 0 0); }
            //    (solid-body rotation about centre, plus a uniform U)
            // or { type taylorGreen; U 1; L 1; }   (sets p as well)
            // pressure { type rotatingSquarePatch; L 1; omega 1; centre (0 0 0); }
            //    (incompressible pressure of a rotating square patch)
        }
        lid
        {
            type    wall;
            min     (0 1 0);
            max     (1 1.1 0);
            // On a wall region: the wall velocity of the no-slip condition
            // (wall particles never move; give a velocity tangential to
            // the wall: a lid, a belt, a spinning cylinder with rotation)
            velocity { type uniform; U (1 0 0); }
        }
    }
    \endverbatim

    \table
        Property   | Description                                  | Required | Default
        origin     | lattice origin [m]                           | no  | (0 0 0)
        hydrostatic | hydrostatic initial density                 | no  | no
        freeSurface | free-surface height along -g [m]            | no  | fluid top
        regions    | dictionary of regions                        | yes |
        type       | fluid or wall                                | yes |
        min, max   | box corners [m]                              | yes |
        holes      | list of { min; max; } boxes left out         | no  | ()
        velocity   | initial velocity of a fluid region           | no  | zero
        pressure   | initial pressure of a fluid region           | no  | hydrostatic/none
        maxParticles | refuse more particles than this            | no  | 5e7
    \endtable

    velocity: uniform (U), rotation (omega, centre; U, default zero) or
    taylorGreen (U, L); pressure: rotatingSquarePatch (L, omega; centre,
    default (0 0 0); terms, default 100).

    Errors (FatalIOError naming the entry and the file), before anything is
    written: an entry not listed here (a misspelled keyword, at the top or
    in a region, a hole, a velocity or a pressure; the valid ones are
    listed), a region or a velocity given as a word instead of a
    dictionary, an empty region, a fluid particle inside a wall region,
    dx not finite and positive (constant/sphProperties; read with the
    floating-point trap paused, so that 1e999 is an error, not a SIGFPE),
    more than maxParticles particles (estimated from the region volumes
    over dx^D before anything is allocated) or a lattice of more than 100
    maxParticles points.  A lattice point inside two regions of the same
    type goes to the first of them in the dictionary (reported), so no two
    particles share a position.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "caseLock.H"
#include "Time.H"
#include "IOdictionary.H"
#include "boundBox.H"
#include "uniformDimensionedFields.H"
#include "equationOfState.H"
#include "cloudIO.H"
#include "OSspecific.H"
#include "DynamicField.H"
#include "labelVector.H"
#include "mathematicalConstants.H"
#include "setupChecks.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

struct region
{
    word name;
    bool fluid;
    boundBox box;
    List<boundBox> holes;
    const dictionary* dict;

    bool contains(const point& p, const label dim) const
    {
        auto inside = [&](const boundBox& b)
        {
            for (label d = 0; d < dim; ++d)
            {
                if (!(p[d] > b.min()[d] && p[d] < b.max()[d])) return false;
            }
            return true;
        };
        if (!inside(box)) return false;
        for (const boundBox& h : holes)
        {
            if (inside(h)) return false;
        }
        return true;
    }
};

//- Check a region's velocity dictionary (type and entries)
void checkVelocity(const dictionary& vd, const word& regionName)
{
    const word vt(vd.get<word>("type"));
    const string what("the velocity of region " + regionName);
    if (vt == "uniform")
    {
        SPH::setupChecks::checkEntries(vd, {"type", "U"}, what);
        (void)vd.get<vector>("U");
    }
    else if (vt == "rotation")
    {
        SPH::setupChecks::checkEntries
        (
            vd, {"type", "omega", "centre", "U"}, what
        );
        (void)vd.get<scalar>("omega");
        (void)vd.get<point>("centre");
    }
    else if (vt == "taylorGreen")
    {
        SPH::setupChecks::checkEntries(vd, {"type", "U", "L"}, what);
        (void)vd.get<scalar>("U");
        if (!(vd.get<scalar>("L") > 0))
        {
            FatalIOErrorInFunction(vd)
                << "Entry 'L' of " << what.c_str() << " must be positive"
                << exit(FatalIOError);
        }
    }
    else
    {
        FatalIOErrorInFunction(vd)
            << "Unknown velocity type " << vt
            << " (valid: uniform rotation taylorGreen)"
            << exit(FatalIOError);
    }
}


//- Check a region's pressure dictionary (type and entries)
void checkPressure(const dictionary& pd, const word& regionName)
{
    const word pt(pd.get<word>("type"));
    if (pt != "rotatingSquarePatch")
    {
        FatalIOErrorInFunction(pd)
            << "Unknown pressure type " << pt
            << " (valid: rotatingSquarePatch)" << exit(FatalIOError);
    }
    SPH::setupChecks::checkEntries
    (
        pd, {"type", "L", "omega", "centre", "terms"},
        "the pressure of region " + regionName
    );
    if (!(pd.get<scalar>("L") > 0))
    {
        FatalIOErrorInFunction(pd)
            << "Entry 'L' of the pressure of region " << regionName
            << " must be positive" << exit(FatalIOError);
    }
    (void)pd.get<scalar>("omega");
}


//- Initial pressure of a region's 'pressure' dictionary
scalar initialPressure(const dictionary& pd, const point& x, const scalar rho0)
{
    const word pt(pd.get<word>("type"));
    if (pt == "rotatingSquarePatch")
    {
        // Incompressible pressure of a square patch of side L in rigid
        // rotation omega, p = 0 on its free boundary (Colagrossi 2005):
        // p = sum_{m,n odd} -32 rho omega^2
        //       / (m n pi^2 ((m pi/L)^2 + (n pi/L)^2)) sin(m pi x*/L) sin(n pi y*/L)
        const scalar L = pd.get<scalar>("L");
        const scalar omega = pd.get<scalar>("omega");
        const point c(pd.getOrDefault<point>("centre", Zero));
        const label terms = pd.getOrDefault<label>("terms", 100);
        const scalar pi = constant::mathematical::pi;
        const scalar xs = x.x() - c.x() + 0.5*L, ys = x.y() - c.y() + 0.5*L;
        scalar p = 0;
        for (label m = 1; m < terms; m += 2)
        {
            const scalar sm = std::sin(m*pi*xs/L);
            for (label n = 1; n < terms; n += 2)
            {
                p += -32*rho0*omega*omega
                   /(m*n*pi*pi*(sqr(m*pi/L) + sqr(n*pi/L)))
                   *sm*std::sin(n*pi*ys/L);
            }
        }
        return p;
    }
    FatalIOErrorInFunction(pd)
        << "Unknown pressure type " << pt << " (valid: rotatingSquarePatch)"
        << exit(FatalIOError);
    return 0;
}


//- The note and the options of the utility
void addOptions()
{
    argList::addNote
    (
        "Fill boxes with fluid and wall particles on a lattice and write the"
        " start time of an sphFoam case"
    );
    argList::noParallel();
    argList::addOption
    (
        "dict",
        "file",
        "Alternative to system/sphSetParticlesDict"
    );
}


//- The set-up dictionary: -dict, or system/sphSetParticlesDict
IOobject setDictIO(const argList& args, const Time& runTime)
{
    const fileName dictPath
    (
        args.getOrDefault<fileName>
        (
            "dict",
            runTime.system()/"sphSetParticlesDict"
        )
    );
    return IOobject
    (
        dictPath.name(),
        dictPath.path().isAbsolute()
      ? dictPath.path()
      : fileName(runTime.path()/dictPath.path()),
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );
}


//- The dimension of sphProperties: 2 or 3
label readDimension(const dictionary& sphProperties)
{
    const label dim = sphProperties.get<label>("dimension");
    if (dim != 2 && dim != 3)
    {
        FatalIOErrorInFunction(sphProperties)
            << "Entry 'dimension' must be 2 or 3, found " << dim
            << exit(FatalIOError);
    }
    return dim;
}


//- Gravity of constant/g; zero without the file
vector readGravity(const Time& runTime)
{
    vector g(Zero);
    IOobject gIO
    (
        "g", runTime.constant(), runTime,
        IOobject::READ_IF_PRESENT, IOobject::NO_WRITE, false
    );
    if (gIO.typeHeaderOk<uniformDimensionedVectorField>(true))
    {
        gIO.readOpt() = IOobject::MUST_READ;
        g = uniformDimensionedVectorField(gIO).value();
    }
    return g;
}


//- A region of the dictionary, checked
region readRegion(const entry& e, const label dim)
{
    const dictionary& rd = e.dict();
    region r;
    r.name = e.keyword();
    r.dict = &rd;
    SPH::setupChecks::checkEntries
    (
        rd, {"type", "min", "max", "holes", "velocity", "pressure"},
        "region " + r.name
    );
    const word type(rd.get<word>("type"));
    if (type != "fluid" && type != "wall")
    {
        FatalIOErrorInFunction(rd)
            << "Entry 'type' of region " << r.name
            << " must be fluid or wall, found " << type
            << exit(FatalIOError);
    }
    r.fluid = (type == "fluid");
    r.box = boundBox(rd.get<point>("min"), rd.get<point>("max"));
    for (label d = 0; d < dim; ++d)
    {
        if (!(r.box.max()[d] > r.box.min()[d]))
        {
            FatalIOErrorInFunction(rd)
                << "Region " << r.name << ": 'max' must exceed 'min' in"
                << " every direction" << exit(FatalIOError);
        }
    }
    if (const entry* he = rd.findEntry("holes", keyType::LITERAL))
    {
        if (he->isDict())
        {
            // (OpenFOAM would abort: a dictionary read as a list)
            FatalIOErrorInFunction(rd)
                << "Entry 'holes' of region " << r.name << " of "
                << rd.name() << " must be a list of boxes,"
                << " ( { min (...); max (...); } ... ), found a dictionary"
                << exit(FatalIOError);
        }
        const List<dictionary> hl(he->stream());
        r.holes.setSize(hl.size());
        forAll(hl, k)
        {
            SPH::setupChecks::checkEntries
            (
                hl[k], {"min", "max"},
                "hole " + Foam::name(k) + " of region " + r.name
            );
            r.holes[k] =
                boundBox(hl[k].get<point>("min"), hl[k].get<point>("max"));
        }
    }
    if (const dictionary* vd = SPH::setupChecks::optionalSubDict(rd, "velocity"))
    {
        checkVelocity(*vd, r.name);
    }
    if (const dictionary* pd = SPH::setupChecks::optionalSubDict(rd, "pressure"))
    {
        checkPressure(*pd, r.name);
    }

    return r;
}


//- The regions of the dictionary, checked; FatalIOError for none
DynamicList<region> readRegions(const dictionary& setDict, const label dim)
{
    const dictionary& regionsDict =
        SPH::setupChecks::subDict(setDict, "regions");
    // A region given as a word or a value is refused, not skipped
    SPH::setupChecks::allSubDicts(regionsDict, "region");
    DynamicList<region> regions;
    for (const entry& e : regionsDict)
    {
        regions.append(readRegion(e, dim));
    }
    if (regions.empty())
    {
        FatalIOErrorInFunction(regionsDict)
            << "No regions given" << exit(FatalIOError);
    }
    return regions;
}


//- Before anything is allocated: the particle count from the region
//  volumes (box less its holes) over dx^D, and the lattice points visited
//  (the bounding box of the regions over dx^D)
void checkLatticeSize
(
    const UList<region>& regions,
    const boundBox& all,
    const point& origin,
    const scalar dx,
    const label dim,
    const dictionary& sphProperties,
    const dictionary& setDict
)
{
    auto points = [&](const boundBox& b)
    {
        double n = 1;
        for (label d = 0; d < dim; ++d)
        {
            n *= Foam::max(b.max()[d] - b.min()[d], 0.0)/dx;
        }
        return n;
    };
    double nEstimate = 0;
    for (const region& r : regions)
    {
        double nr = points(r.box);
        for (const boundBox& h : r.holes)
        {
            boundBox hb(h);
            hb.min() = Foam::max(hb.min(), r.box.min());
            hb.max() = Foam::min(hb.max(), r.box.max());
            nr -= points(hb);
        }
        nEstimate += Foam::max(nr, 0.0);
    }
    SPH::setupChecks::checkParticleCount
    (
        sphProperties, dx, nEstimate, setDict, "particles"
    );
    double nLattice = 1;
    bool labelOverflow = false;
    for (label d = 0; d < dim; ++d)
    {
        const double nd =
            (all.max()[d] - all.min()[d])/dx + 3
          + std::abs(all.min()[d] - origin[d])/dx;
        labelOverflow = labelOverflow || !(nd < 0.5*double(labelMax));
        nLattice *= nd;
    }
    const double maxLattice =
        100*SPH::setupChecks::maxParticles(setDict);
    if (labelOverflow || !(nLattice <= maxLattice))
    {
        FatalIOErrorInFunction(sphProperties)
            << "Entry 'dx' = " << dx << " of " << sphProperties.name()
            << ": the lattice over the regions' bounding box " << all
            << " has about " << nLattice << " points, more than 100"
            << " maxParticles = " << maxLattice << " (" << setDict.name()
            << ") or than a label can count: give a larger dx"
            << exit(FatalIOError);
    }
}


//- The region that takes lattice point p (the first of its type; fluid
//  before wall): -1 for none; counts the points inside two regions of the
//  same type.  FatalIOError for a point inside a fluid and a wall region
label ownerOf
(
    const UList<region>& regions,
    const point& p,
    const label dim,
    label& nSameType,
    labelPair& sameTypePair
)
{
    label wallOwner = -1, fluidOwner = -1;
    forAll(regions, ri)
    {
        if (!regions[ri].contains(p, dim)) continue;
        label& o = regions[ri].fluid ? fluidOwner : wallOwner;
        if (o < 0)
        {
            o = ri;
        }
        else
        {
            // Same type: the first region keeps the point
            if (!nSameType) sameTypePair = labelPair(o, ri);
            ++nSameType;
        }
    }
    if (fluidOwner >= 0 && wallOwner >= 0)
    {
        FatalIOErrorInFunction(*regions[fluidOwner].dict)
            << "Fluid region " << regions[fluidOwner].name
            << " overlaps wall region " << regions[wallOwner].name
            << " at " << p << exit(FatalIOError);
    }
    return fluidOwner >= 0 ? fluidOwner : wallOwner;
}


//- Initial velocity at p of a region's 'velocity' dictionary (none: zero)
vector initialVelocity(const dictionary* vd, const point& p)
{
    vector u(Zero);
    // On a wall region the velocity is the wall's for the
    // no-slip condition: the particles stay where they are
    // (a lid, a belt, a spinning cylinder)
    if (vd)
    {
        const word vt(vd->get<word>("type"));
        if (vt == "uniform")
        {
            u = vd->get<vector>("U");
        }
        else if (vt == "rotation")
        {
            const scalar omega = vd->get<scalar>("omega");
            const point c(vd->get<point>("centre"));
            u = vd->getOrDefault<vector>("U", Zero)
              + vector(-omega*(p.y() - c.y()), omega*(p.x() - c.x()), 0);
        }
        else if (vt == "taylorGreen")
        {
            const scalar U0 = vd->get<scalar>("U");
            const scalar L = vd->get<scalar>("L");
            const scalar k2 = constant::mathematical::twoPi/L;
            u = vector
            (
                -U0*std::cos(k2*p.x())*std::sin(k2*p.y()),
                 U0*std::sin(k2*p.x())*std::cos(k2*p.y()),
                 0
            );
        }
        else
        {
            FatalIOErrorInFunction(*vd)
                << "Unknown velocity type " << vt
                << " (valid: uniform rotation taylorGreen)"
                << exit(FatalIOError);
        }
    }
    return u;
}


//- Fill the regions on the lattice origin + (i + 1/2) dx: the positions,
//  velocities, types and regions of the particles.  Reports the points
//  inside two regions of the same type and the particles per region;
//  FatalIOError for a region without a lattice point
void fillLattice
(
    const UList<region>& regions,
    const boundBox& all,
    const point& origin,
    const scalar dx,
    const label dim,
    DynamicField<point>& pos,
    DynamicField<vector>& U,
    DynamicList<label>& type,
    DynamicList<label>& owner
)
{
    labelVector lo(Zero), hi(Zero);
    for (label d = 0; d < dim; ++d)
    {
        lo[d] = label(std::floor((all.min()[d] - origin[d])/dx)) - 1;
        hi[d] = label(std::ceil((all.max()[d] - origin[d])/dx)) + 1;
    }

    labelList count(regions.size(), Zero);
    label nSameType = 0;
    labelPair sameTypePair(-1, -1);

    for (label k = (dim == 3 ? lo[2] : 0); k <= (dim == 3 ? hi[2] : 0); ++k)
    {
        for (label j = lo[1]; j <= hi[1]; ++j)
        {
            for (label i = lo[0]; i <= hi[0]; ++i)
            {
                const point p
                (
                    origin.x() + (i + 0.5)*dx,
                    origin.y() + (j + 0.5)*dx,
                    dim == 3 ? origin.z() + (k + 0.5)*dx : origin.z()
                );
                const label ri =
                    ownerOf(regions, p, dim, nSameType, sameTypePair);
                if (ri < 0) continue;

                pos.append(p);
                type.append(regions[ri].fluid ? 0 : 1);
                owner.append(ri);
                ++count[ri];
                U.append
                (
                    initialVelocity(regions[ri].dict->findDict("velocity"), p)
                );
            }
        }
    }

    if (nSameType)
    {
        Info<< "Regions of the same type overlap (e.g. "
            << regions[sameTypePair.first()].name << " and "
            << regions[sameTypePair.second()].name << "): " << nSameType
            << " lattice points lie inside more than one; each goes to the"
            << " first of its regions in the dictionary (one particle per"
            << " point)" << endl;
    }

    forAll(regions, ri)
    {
        if (count[ri] == 0)
        {
            FatalIOErrorInFunction(*regions[ri].dict)
                << "Region " << regions[ri].name << " holds no lattice point"
                << " (box smaller than dx = " << dx << "?)"
                << exit(FatalIOError);
        }
        Info<< "Region " << regions[ri].name << ": " << count[ri] << " "
            << (regions[ri].fluid ? "fluid" : "wall") << " particles" << endl;
    }
}


//- Highest and lowest fluid particle along up (-GREAT, GREAT without
//  fluid) and the largest fluid speed
void fluidExtent
(
    const UList<point>& pos,
    const UList<vector>& U,
    const labelUList& type,
    const vector& up,
    scalar& sTop,
    scalar& sBottom,
    scalar& U0
)
{
    sTop = -GREAT;
    sBottom = GREAT;
    U0 = 0;
    forAll(pos, i)
    {
        if (type[i] == 0)
        {
            sTop = max(sTop, pos[i] & up);
            sBottom = min(sBottom, pos[i] & up);
            U0 = max(U0, mag(U[i]));
        }
    }
}


//- Add to pi the initial pressure of a fluid particle at x of region r
//  beyond the background and hydrostatic pressures: that of a Taylor-Green
//  velocity, and that of the region's 'pressure' dictionary
void addRegionPressure
(
    scalar& pi,
    const region& r,
    const point& x,
    const scalar rho0
)
{
    const dictionary* vd = r.dict->findDict("velocity");
    if (vd && vd->get<word>("type") == "taylorGreen")
    {
        const scalar Ut = vd->get<scalar>("U");
        const scalar k4 = 2*constant::mathematical::twoPi/vd->get<scalar>("L");
        pi += -rho0*Ut*Ut/4*(std::cos(k4*x.x()) + std::cos(k4*x.y()));
    }
    const dictionary* pd = r.dict->findDict("pressure");
    if (pd)
    {
        pi += initialPressure(*pd, x, rho0);
    }
}


//- Pressure, density and mass of the particles: the background
//  pressure, the hydrostatic pressure below the free surface H if asked,
//  and the pressure of the fluid regions
void initialState
(
    const UList<region>& regions,
    const labelUList& owner,
    const labelUList& type,
    const UList<point>& pos,
    const SPH::equationOfState& eos,
    const scalar rho0,
    const bool hydrostatic,
    const scalar gMag,
    const vector& up,
    const scalar H,
    const scalar dx,
    const label dim,
    scalarField& rho,
    scalarField& p,
    scalarField& mass
)
{
    const label n = pos.size();
    rho.setSize(n, rho0);
    p.setSize(n, Zero);
    mass.setSize(n);
    const scalar pb = eos.backgroundPressure();
    forAll(pos, i)
    {
        scalar pi = pb;
        if (hydrostatic && gMag > 0)
        {
            pi += rho0*gMag*max(H - (pos[i] & up), 0.0);
        }
        if (type[i] == 0)
        {
            addRegionPressure(pi, regions[owner[i]], pos[i], rho0);
        }
        p[i] = pi;
        rho[i] = eos.density(pi);
        mass[i] = rho[i]*std::pow(dx, dim);
    }
}


//- Write the cloud as the start time, keeping anything else there (e.g. a
//  mesh or fields)
void writeStartTime
(
    Time& runTime,
    const word& cloudName,
    const vectorField& pos,
    const vectorField& U,
    const scalarField& rho,
    const scalarField& p,
    const scalarField& mass,
    const labelUList& type
)
{
    const label n = pos.size();
    const word timeName(runTime.timeName());
    const fileName tmp(SPH::cloudIO::writingDir(runTime, timeName));
    if (isDir(runTime.path()/tmp)) rmDir(runTime.path()/tmp);
    SPH::cloudIO::writeCloud
    (
        runTime, tmp, timeName, cloudName,
        pos, U, rho, p, mass, labelField(type), labelField(identity(n))
    );
    // Keep anything else of the start time (e.g. a mesh or fields)
    if (isDir(runTime.path()/timeName))
    {
        for
        (
            const fileName& sub
          : {
                fileName("lagrangian")/cloudName,
                fileName("uniform")/"lagrangian"/cloudName
            }
        )
        {
            const fileName to(runTime.path()/timeName/sub);
            if (isDir(to)) rmDir(to);
            mkDir(to.path());
            mv(runTime.path()/tmp/sub, to);
        }
        rmDir(runTime.path()/tmp);
    }
    else
    {
        SPH::cloudIO::commit(runTime, timeName);
    }
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    addOptions();

    #include "setRootCase.H"

    // It writes the start time: not while a run (or another set-up) works
    // in the case
    SPH::caseLock lock(args.path(), "sphSetParticles");

    // The dictionaries are read with the floating-point trap paused: a
    // literal such as 1e999 then becomes a bad token (a FatalIOError naming
    // the entry) instead of a SIGFPE inside OpenFOAM's number reader
    autoPtr<SPH::setupChecks::fpeTrapPause> fpePause
    (
        new SPH::setupChecks::fpeTrapPause
    );

    #include "createTime.H"

    IOdictionary sphProperties
    (
        IOobject
        (
            "sphProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );

    IOdictionary setDict(setDictIO(args, runTime));

    // Nothing silently ignored: the entries of the set-up dictionary
    SPH::setupChecks::checkEntries
    (
        setDict,
        {"origin", "hydrostatic", "freeSurface", "regions", "maxParticles"}
    );

    const label dim = readDimension(sphProperties);
    const scalar dx = SPH::setupChecks::spacing(sphProperties, dim);
    const word cloudName
    (
        sphProperties.getOrDefault<word>("cloudName", "particles")
    );
    const dictionary& fluidDict =
        SPH::setupChecks::subDict(sphProperties, "fluid");
    autoPtr<SPH::equationOfState> eos
    (
        SPH::equationOfState::New
        (
            SPH::setupChecks::subDict(fluidDict, "equationOfState")
        )
    );
    const scalar rho0 = eos->rho0();

    const vector g(readGravity(runTime));
    fpePause.clear();
    const scalar gMag = mag(g);
    const vector up = gMag > 0 ? -g/gMag : vector(Zero);

    const point origin(setDict.getOrDefault<point>("origin", Zero));
    const bool hydrostatic = setDict.getOrDefault<bool>("hydrostatic", false);

    const DynamicList<region> regions(readRegions(setDict, dim));

    // Lattice over the union of the boxes
    boundBox all(boundBox::invertedBox);
    for (const region& r : regions) all.add(r.box);

    checkLatticeSize(regions, all, origin, dx, dim, sphProperties, setDict);

    DynamicField<point> pos;
    DynamicField<vector> U;
    DynamicList<label> type;
    DynamicList<label> owner;
    fillLattice(regions, all, origin, dx, dim, pos, U, type, owner);

    // Free surface and sound speed
    scalar sTop, sBottom, U0;
    fluidExtent(pos, U, type, up, sTop, sBottom, U0);
    const bool anyFluid = (sTop > -GREAT);
    const scalar H =
        setDict.getOrDefault<scalar>("freeSurface", anyFluid ? sTop + 0.5*dx : 0);
    if (!anyFluid)
    {
        WarningInFunction
            << "No fluid particles: sphFoam will refuse this case" << endl;
    }
    eos->resolveSoundSpeed
    (
        gMag, (gMag > 0 && anyFluid) ? sTop - sBottom + dx : 0, U0
    );

    scalarField rho, p, mass;
    initialState
    (
        regions, owner, type, pos, *eos, rho0, hydrostatic, gMag, up, H,
        dx, dim, rho, p, mass
    );
    const label n = pos.size();

    const word timeName(runTime.timeName());
    writeStartTime(runTime, cloudName, pos, U, rho, p, mass, type);

    Info<< nl << "Wrote " << n << " particles (" << findIndices(type, 0).size()
        << " fluid) to " << runTime.path()/timeName/"lagrangian"/cloudName
        << nl << "    dx = " << dx << ", c0 = " << eos->c0()
        << (hydrostatic ? ", hydrostatic density" : "") << nl << endl;

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
