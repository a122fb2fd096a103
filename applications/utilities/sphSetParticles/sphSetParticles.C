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
            // or { type expression; U "vector(-100*x, 100*y, 0)"; }
            //    (a vector function of the position x, y, z)
            // pressure { type rotatingSquarePatch; L 1; omega 1; centre (0 0 0); }
            //    (incompressible pressure of a rotating square patch)
            // or pressure { type expression; p "5000*(1 - x*x - y*y)"; }
            //    (a scalar function of x, y, z [Pa])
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
        velocity   | initial velocity (wall region: wall velocity) | no  | zero
        pressure   | initial pressure of a fluid region, added to the background and hydrostatic ones | no | none
        maxParticles | refuse more particles than this            | no  | 5e7
    \endtable

    velocity: uniform (U), rotation (omega, centre; U, default zero),
    taylorGreen (U, L) or expression (U, a quoted vector expression);
    pressure: rotatingSquarePatch (L, omega; centre, default (0 0 0);
    terms, default 100) or expression (p, a quoted scalar expression [Pa]).
    See Foam::SPH::regionInitialConditions.  An expression is a function of
    the particle's position x, y, z [m] with + - * / ^ (or pow), the
    functions sin cos tan asin acos atan sinh cosh tanh exp log log10 sqrt
    sqr abs sign floor ceil mag pow atan2 min max hypot, the constant pi and
    vector(a, b, c) (Foam::SPH::positionExpression).  The pressure p_i of a
    particle is the background pressure of the equation of state, plus the
    hydrostatic one (hydrostatic yes), plus its region's (a Taylor-Green
    velocity's, the 'pressure' dictionary's); rho_i =
    equationOfState::density(p_i), m_i = rho_i dx^D.

    Errors (FatalIOError naming the entry and the file), before anything is
    written: an entry not listed here (a misspelled keyword, at the top or
    in a region, a hole, a velocity or a pressure; the valid ones are
    listed), a region or a velocity given as a word instead of a
    dictionary, an empty region, a fluid particle inside a wall region,
    dx not finite and positive (constant/sphProperties; read with the
    floating-point trap paused, so that 1e999 is an error, not a SIGFPE),
    an expression with a syntax error (shown with a caret at the column),
    an unknown variable or function, a scalar where a vector is needed or
    the reverse, or a value that is not finite at a particle (its position
    named), a pressure on a wall region, a pressure whose density through
    the inverse equation of state is not positive (the particle named),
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
#include "setupChecks.H"
#include "initialState.H"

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
    return r;
}


//- The regions of the dictionary and their initial velocity and
//  pressure, checked; FatalIOError for none
DynamicList<region> readRegions
(
    const dictionary& setDict,
    const label dim,
    PtrList<SPH::regionInitialConditions>& initialConditions
)
{
    const dictionary& regionsDict =
        SPH::setupChecks::subDict(setDict, "regions");
    // A region given as a word or a value is refused, not skipped
    SPH::setupChecks::allSubDicts(regionsDict, "region");
    DynamicList<region> regions;
    for (const entry& e : regionsDict)
    {
        regions.append(readRegion(e, dim));
        initialConditions.append
        (
            new SPH::regionInitialConditions
            (
                e.dict(), e.keyword(), regions.last().fluid
            )
        );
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


//- Fill the regions on the lattice origin + (i + 1/2) dx: the positions,
//  types and regions of the particles.  Reports the points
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

    const vector g(readGravity(runTime));
    fpePause.clear();

    const point origin(setDict.getOrDefault<point>("origin", Zero));

    // The regions, with their initial velocity and pressure (expressions
    // parsed and checked here, before any particle is made)
    PtrList<SPH::regionInitialConditions> initialConditions;
    const DynamicList<region> regions
    (
        readRegions(setDict, dim, initialConditions)
    );

    // Lattice over the union of the boxes
    boundBox all(boundBox::invertedBox);
    for (const region& r : regions) all.add(r.box);

    checkLatticeSize(regions, all, origin, dx, dim, sphProperties, setDict);

    DynamicField<point> pos;
    DynamicList<label> type;
    DynamicList<label> owner;
    fillLattice(regions, all, origin, dx, dim, pos, type, owner);

    if (findIndex(type, 0) < 0)
    {
        WarningInFunction
            << "No fluid particles: sphFoam will refuse this case" << endl;
    }

    // Velocity, sound speed, pressure, density and mass (every check done
    // before anything is written)
    const SPH::initialState state
    (
        setDict, initialConditions, pos, type, owner, *eos, g, dx, dim
    );
    const label n = pos.size();

    const word timeName(runTime.timeName());
    writeStartTime
    (
        runTime, cloudName, pos, state.U(), state.rho(), state.p(),
        state.mass(), type
    );

    Info<< nl << "Wrote " << n << " particles (" << findIndices(type, 0).size()
        << " fluid) to " << runTime.path()/timeName/"lagrangian"/cloudName
        << nl << "    dx = " << dx << ", c0 = " << eos->c0()
        << (state.hydrostatic() ? ", hydrostatic density" : "") << nl << endl;

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
