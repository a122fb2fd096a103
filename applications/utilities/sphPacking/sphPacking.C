/*---------------------------------------------------------------------------*\
Application
    sphPacking

Description
    Fills fluid and wall regions of any geometry (boxes, cylinders, spheres,
    closed STL surfaces, their unions and differences) with particles and
    packs them with the algorithm of Colagrossi et al., Comput. Phys.
    Commun. 183 (2012) 1641 (see Foam::SPH::particlePacking): a lattice cut
    by the geometry, wall particles in body-fitted layers, then a damped
    pseudo-dynamics driven by -grad Gamma with the walls moving inside their
    layers and a frozen layer beyond the free surfaces, until Gamma is
    uniform.  Writes

      - the start time of an sphFoam case (<startTime>/lagrangian/<cloud>/:
        positions, U, rho, p, mass, type, origId) as sphSetParticles does:
        U of the region's velocity (zero without one), p the background
        pressure of the equation of state, plus the hydrostatic pressure
        (hydrostatic yes: p = rho0 |g| (H - s), s the height against g, H
        the free surface), plus the region's pressure; rho_i =
        equationOfState::density(p_i), masses rho_i dx^D;
      - VTK/sphPacking/lagrangian/<cloud>/<cloud>_<iteration>.vtp (+ .series):
        the lattice (iteration 0) and the packed state, with role (0 fluid,
        1 wall, 2 frozen), region, Gamma and grad Gamma h;
      - postProcessing/sphPacking/metrics.dat: Gamma statistics (all fluid,
        interior, near-wall, near-free-surface, wall particles), max
        |grad Gamma| h and the minimum pair distance over dx, for the cut
        lattice and for the packed state.

    The cut lattice is the fluid lattice with the wall particles moved onto
    their body-fitted layers: the distribution the packing starts from,
    whose gaps and overlaps along curved walls the packing removes.
    Options: -lattice writes the cut lattice (no packing), for comparisons.

Usage
    sphPacking [-dict file] [-lattice] [-case dir]

    system/sphPackingDict: regions and packing controls as in
    Foam::SPH::particlePacking, plus
    \table
        Property    | Description                               | Required | Default
        hydrostatic | hydrostatic initial density               | no  | no
        freeSurface | free-surface height along -g [m]          | no  | fluid top + dx/2
        maxParticles | refuse a lattice of more points than this | no  | 5e7
        velocity    | (in a region) initial velocity; wall region: wall velocity | no | zero
        pressure    | (in a fluid region) initial pressure added to the background and hydrostatic ones | no | none
    \endtable
    A region's velocity and pressure are those of sphSetParticles
    (Foam::SPH::regionInitialConditions), e.g.
    \verbatim
    water
    {
        type     fluid;
        shape    { type box; min (0 0 0); max (1 1 0); }
        velocity { type expression; U "vector(-100*x, 100*y, 0)"; }
        pressure { type expression; p "5000*(1 - x*x - y*y)"; }
    }
    \endverbatim
    (velocity: uniform, rotation, taylorGreen, expression; pressure:
    rotatingSquarePatch, expression; expressions of the position x, y, z
    with + - * / ^, sin cos tan exp log sqrt sqr mag atan2 abs pow ...,
    pi and vector(a, b, c): Foam::SPH::positionExpression).
    Any other entry is refused (FatalIOError listing the valid ones).
    constant/sphProperties: dimension, dx, kernel, cloudName and
    fluid/equationOfState (as for sphFoam).

    Errors (FatalIOError naming the entry and the file), before anything is
    written: an STL that is not closed or cannot be read (bytes that are
    not a surface, an unknown extension: the supported ones are listed), a
    region with no particle, fluid and wall regions that overlap, two
    particles at the same position, an unknown entry (a misspelled keyword
    in any of the dictionaries), a word where a dictionary is expected
    (kernel, fluid, a region, a shape), dx not finite and positive (read
    with the floating-point trap paused: 1e999 is an error, not a SIGFPE),
    a lattice of more than maxParticles points (estimated from the
    regions' bounding box over dx^D before anything is allocated), and the
    errors of a velocity or pressure: unknown type or entry, an expression
    with a syntax error (a caret under the column), an unknown variable or
    function, a scalar where a vector is needed or the reverse (these when
    the dictionary is read), a value that is not finite at a particle or a
    density through the inverse equation of state that is not positive
    (the particle named; these after the packing, which moves the
    particles, and before anything is written: the VTK frame of the cut
    lattice is kept until every check has passed).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "threadPolicy.H"
#include "caseLock.H"
#include "Time.H"
#include "IOdictionary.H"
#include "uniformDimensionedFields.H"
#include "equationOfState.H"
#include "kernel.H"
#include "particlePacking.H"
#include "cloudIO.H"
#include "vtkCloudWriter.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "DynamicField.H"
#include "setupChecks.H"
#include "initialState.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

void writeMetrics
(
    OFstream& os,
    const word& stage,
    const SPH::packingMetrics& m,
    const label iterations
)
{
    auto row = [&](const char* set, const SPH::packingStatistics& s)
    {
        os  << stage << ' ' << set << ' ' << s.n << ' ' << s.mean << ' '
            << s.std << ' ' << s.min << ' ' << s.max << nl;
    };
    row("fluid", m.fluid);
    row("interior", m.interior);
    row("nearWall", m.nearWall);
    row("nearFreeSurface", m.nearFreeSurface);
    row("wall", m.wall);
    os  << stage << " maxGradGammaH " << m.maxGradGammaH << nl
        << stage << " minPairFluidOverDx " << m.minPairFluid << nl
        << stage << " minPairAllOverDx " << m.minPairAll << nl
        << stage << " iterations " << iterations << nl;
}


//- What the VTK output shows of a state of the packing
struct vtkFrame
{
    vectorField positions;
    labelField role, region;
    scalarField Gamma;
    vectorField gradGammaH;
};


template<int D>
vtkFrame frameOf(const SPH::particlePacking<D>& packer)
{
    const label n = packer.particles().size();
    vtkFrame f;
    f.positions = packer.positions();
    f.role.setSize(n);
    f.region.setSize(n);
    f.Gamma.setSize(n);
    f.gradGammaH.setSize(n, Zero);
    for (label i = 0; i < n; ++i)
    {
        f.role[i] = packer.role(i);
        f.region[i] = packer.region(i);
        f.Gamma[i] = packer.Gamma()[i];
        for (int d = 0; d < D; ++d)
        {
            f.gradGammaH[i][d] = packer.gradGamma()[i][d]*packer.h();
        }
    }
    return f;
}


void writeVTK
(
    SPH::vtkCloudWriter& writer,
    const vtkFrame& f,
    const label index
)
{
    writer.clear();
    writer.setPositions(f.positions);
    writer.addField("role", f.role);
    writer.addField("region", f.region);
    writer.addField("Gamma", f.Gamma);
    writer.addField("gradGammaH", f.gradGammaH);
    const fileName file = writer.write(scalar(index), index);
    Info<< "Wrote " << file << endl;
}


//- postProcessing/sphPacking/metrics.dat: the metrics of the cut lattice
//  and (unless latticeOnly) of the packed particles
void writeMetricsFile
(
    const Time& runTime,
    const scalar dx,
    const scalar h,
    const SPH::packingMetrics& before,
    const SPH::packingMetrics& after,
    const label iterations,
    const bool latticeOnly
)
{
    const fileName dir(runTime.path()/"postProcessing"/"sphPacking");
    mkDir(dir);
    OFstream os(dir/"metrics.dat");
    os.precision(8);
    os  << "# sphPacking metrics: Gamma = sum_j W_ij V_j (fluid, wall and"
        << " frozen neighbours), dx = " << dx << ", h = " << h
        << nl << "# stage set n mean std min max" << nl;
    writeMetrics(os, "lattice", before, 0);
    if (!latticeOnly)
    {
        writeMetrics(os, "packed", after, iterations);
    }
    Info<< "Wrote " << os.name() << endl;
}


//- Write the cloud as the start time, keeping anything else there (e.g. a
//  mesh or fields)
void writeStartTime
(
    Time& runTime,
    const word& cloudName,
    const vectorField& pos,
    const labelUList& type,
    const vectorField& U,
    const scalarField& rho,
    const scalarField& p,
    const scalarField& mass
)
{
    const label n = pos.size();
    const word timeName(runTime.timeName());
    const fileName tmp(SPH::cloudIO::writingDir(runTime, timeName));
    if (isDir(runTime.path()/tmp)) rmDir(runTime.path()/tmp);
    SPH::cloudIO::writeCloud
    (
        runTime, tmp, timeName, cloudName,
        pos, U, rho, p, mass, labelField(type),
        labelField(identity(n))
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


template<int D>
void run
(
    Time& runTime,
    const dictionary& sphProperties,
    const dictionary& packingDict,
    const SPH::kernel& kernel,
    SPH::equationOfState& eos,
    const scalar dx,
    const vector& g,
    const word& cloudName,
    const bool latticeOnly
)
{
    SPH::particlePacking<D> packer(packingDict, kernel, dx, runTime.path());

    // Before anything is allocated: the lattice generate() allocates in
    // full (the regions' bounding box widened by the kernel support)
    Info<< "Estimated before allocating: " << packer.latticePoints()
        << " lattice points over the regions' bounding box (limit"
        << " maxParticles " << SPH::setupChecks::maxParticles(packingDict)
        << "); the regions' bounding boxes hold at most "
        << packer.regionPoints() << " particles" << endl;
    SPH::setupChecks::checkParticleCount
    (
        sphProperties, dx, packer.latticePoints(), packingDict,
        "lattice points over the regions' bounding box"
    );
    packer.generate();
    packer.snapWalls();

    // Nothing is written before every check has passed: the VTK frame of
    // the cut lattice is kept until then
    const SPH::packingMetrics before = packer.metrics();
    packer.printMetrics(Info, "cut lattice", before);
    const vtkFrame latticeFrame(frameOf(packer));

    SPH::packingMetrics after = before;
    if (!latticeOnly)
    {
        packer.pack();
        after = packer.metrics();
        packer.printMetrics(Info, "packed", after);
    }

    // No two particles at the same position (overlapping wall layers of
    // two regions snapped onto one another, ...)
    if (after.minPairAll < 1e-6)
    {
        FatalIOErrorInFunction(packingDict)
            << "Two particles at the same position (closest pair "
            << after.minPairAll << " dx apart): overlapping regions in "
            << packingDict.name() << "? Nothing was written"
            << exit(FatalIOError);
    }

    // Start time for sphFoam: fluid and wall particles (the frozen layer
    // is dropped)
    const SPH::particleSet<D>& ps = packer.particles();
    const vectorField allPos(packer.positions());
    DynamicField<point> pos;
    DynamicList<label> type;
    DynamicList<label> region;
    for (label i = 0; i < ps.size(); ++i)
    {
        const SPH::packingRole r = packer.role(i);
        if (r == SPH::packFrozen) continue;
        pos.append(allPos[i]);
        type.append(r == SPH::packFluid ? 0 : 1);
        region.append(packer.region(i));
    }

    // Velocity, sound speed, pressure, density and mass of the regions
    // (FatalIOError for a value that is not finite or a density that is
    // not positive)
    const SPH::initialState state
    (
        packingDict, packer.initialConditions(), pos, type, region, eos,
        g, dx, D
    );

    // Everything checked: write
    SPH::vtkCloudWriter writer
    (
        runTime.path()/"VTK"/"sphPacking", cloudName
    );
    writeVTK(writer, latticeFrame, 0);
    if (!latticeOnly)
    {
        writeVTK(writer, frameOf(packer), max(packer.iterations(), 1));
    }

    writeMetricsFile
    (
        runTime, dx, packer.h(), before, after, packer.iterations(),
        latticeOnly
    );

    const label n = pos.size();
    const word timeName(runTime.timeName());
    writeStartTime
    (
        runTime, cloudName, pos, type, state.U(), state.rho(), state.p(),
        state.mass()
    );

    label nFluid = 0;
    for (const label t : type) nFluid += (t == 0);
    Info<< nl << "Wrote " << n << " particles (" << nFluid << " fluid, "
        << n - nFluid << " wall) to "
        << runTime.path()/timeName/"lagrangian"/cloudName << nl
        << "    dx = " << dx << ", c0 = " << eos.c0()
        << (state.hydrostatic() ? ", hydrostatic density" : "")
        << (latticeOnly ? ", cut lattice (not packed)" : "") << nl << endl;
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    // Before anything else: it may execute the application again
    SPH::threadPolicy::apply(argc, argv);

    argList::addNote
    (
        "Fill fluid and wall regions of any geometry with particles, pack"
        " them (Colagrossi et al. 2012) and write the start time of an"
        " sphFoam case"
    );
    argList::noParallel();
    argList::addOption
    (
        "dict",
        "file",
        "Alternative to system/sphPackingDict"
    );
    argList::addBoolOption
    (
        "lattice",
        "Write the cut lattice (body-fitted wall layers, no packing)"
    );

    #include "setRootCase.H"

    // It writes the start time: not while a run (or another set-up) works
    // in the case
    SPH::caseLock lock(args.path(), "sphPacking");

    autoPtr<SPH::setupChecks::fpeTrapPause> fpePause
    (
        new SPH::setupChecks::fpeTrapPause
    );

    #include "createTime.H"
    #include "createFields.H"

    const bool latticeOnly = args.found("lattice");

    if (dim == 2)
    {
        run<2>
        (
            runTime, sphProperties, packingDict, kernelPtr(), eos(), dx, g, cloudName,
            latticeOnly
        );
    }
    else
    {
        run<3>
        (
            runTime, sphProperties, packingDict, kernelPtr(), eos(), dx, g, cloudName,
            latticeOnly
        );
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
