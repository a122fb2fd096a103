#include "sphSystemD.H"
#include "cloudIO.H"
#include "dictionaryCheck.H"
#include "vtkCloudWriter.H"
#include "kernelDispatch.H"
#include "ratePasses.H"
#include "viscosityTypes.H"
#include "pressureGradientTerm.H"
#include "IOdictionary.H"
#include "uniformDimensionedFields.H"
#include "OSspecific.H"
#include "StringStream.H"
#include "FlatOutput.H"
#include <cmath>
#include <limits>
#include <algorithm>
#include <sys/resource.h>
#ifdef _OPENMP
#include <omp.h>
#endif

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<int D>
Foam::SPH::sphSystemD<D>::sphSystemD(Time& runTime)
:
    sphSystem(runTime),
    dx_(0),
    h_(0),
    logInterval_(100),
    minParticlesPerThread_(1000),
    maxDensityVariation_(0.5),
    kgcContinuity_(false),
    kgcMomentum_(false),
    tic_(false),
    gravityRampTime_(0),
    userDomain_(false),
    zPlane_(0),
    adjustTimeStep_(true),
    maxCo_(0.2),
    maxDeltaT_(GREAT),
    writeVTK_(false),
    vtkAscii_(false),
    backupTime_(0),
    evaluations_(0),
    ratesFromRestart_(false),
    step_(0),
    nRemoved_(0),
    particleSteps_(0),
    lastReportWall_(0),
    lastReportParticleSteps_(0),
    startTime_(runTime.value()),
    startWall_(0),
    machWarned_(0),
    startTimeName_(runTime.timeName()),
    lastWriteIndex_(-1),
    startFluidMass_(0),
    lastReportCpu_(0),
    nThreads_(1),
    bestRate_(0)
{
    readSettings();
    // Cells of side R/2 (5^D stencil): fewer candidates per particle
    cells_.setReach(2);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

namespace
{

//- The model of sub-dictionary 'name', added with 'type defaultType' when
//  the user left it out
template<class Model>
Foam::autoPtr<Model> selectModel
(
    Foam::dictionary& dict,
    const Foam::word& name,
    const Foam::word& defaultType
)
{
    if (!dict.found(name))
    {
        Foam::dictionary d;
        d.add("type", defaultType);
        dict.add(name, d);
        if (Foam::dictionary::writeOptionalEntries)
        {
            // In the list of defaults, like OpenFOAM's own lines
            Foam::InfoErr
                << "Dictionary: " << dict.name().name() << " Entry: " << name
                << " Default: { type " << defaultType << "; }" << Foam::nl;
        }
    }
    return Model::New(dict.subDict(name));
}

} // End anonymous namespace


namespace
{

//- CPU time of the process, all threads [s]
double processCpuTime()
{
    struct rusage ru;
    ::getrusage(RUSAGE_SELF, &ru);
    return
        ru.ru_utime.tv_sec + 1e-6*ru.ru_utime.tv_usec
      + ru.ru_stime.tv_sec + 1e-6*ru.ru_stime.tv_usec;
}

//- The error for the old 'probes' entry of sphProperties
void probesMoved(const Foam::dictionary& dict)
{
    using namespace Foam;
    FatalIOErrorInFunction(dict)
        << "Entry 'probes' of " << dict.name() << " is no longer read:"
        << " probes are a function object now.  Move it to the"
        << " 'functions' of system/controlDict, e.g." << nl << nl
        << "    functions" << nl
        << "    {" << nl
        << "        probes" << nl
        << "        {" << nl
        << "            type            sphProbes;" << nl
        << "            libs            (SPH);" << nl
        << "            fields          (p);" << nl
        << "            points          ((1.61 0.015 0));" << nl
        << "            writeControl    runTime;" << nl
        << "            writeInterval   0.0005;" << nl
        << "        }" << nl
        << "    }" << nl << nl
        << "    (output: postProcessing/probes/<startTime>/<field>;"
        << " see Foam::functionObjects::sphProbes)"
        << exit(FatalIOError);
}

} // End anonymous namespace


template<int D>
void Foam::SPH::sphSystemD<D>::readSettings()
{
    const dictionary& dict = dict_;

    if (dict.found("probes"))
    {
        probesMoved(dict);
    }

    // Every entry known (a misspelled block would leave its defaults in
    // use), every block a block
    dictionaryCheck::allowOnly
    (
        dict,
        {
            "dimension", "dx", "cloudName", "logInterval",
            "minParticlesPerThread", "maxDensityVariation", "kernel", "fluid",
            "densityDiffusion", "walls", "timeScheme", "shifting",
            "kernelCorrection", "tensileInstabilityControl",
            "gravityRampTime", "domain", "caseCheck"
        }
    );
    for
    (
        const word& block
      : {
            "kernel", "fluid", "densityDiffusion", "walls", "timeScheme",
            "shifting", "kernelCorrection", "domain"
        }
    )
    {
        dictionaryCheck::mustBeDict(dict, block);
    }
    {
        const dictionary& fluid = dict.subDict("fluid");
        dictionaryCheck::allowOnly
        (
            fluid, {"rho0", "equationOfState", "viscosity"}
        );
        dictionaryCheck::mustBeDict(fluid, "equationOfState");
        dictionaryCheck::mustBeDict(fluid, "viscosity");
    }

    // The optional entries left out are listed with their defaults
    // (OpenFOAM's writeOptionalEntries, for the reads below)
    Info<< "Defaults of the optional entries left out of " << dict.name()
        << ":" << endl;
    const int writeOptional = dictionary::writeOptionalEntries;
    dictionary::writeOptionalEntries = 1;

    dx_ = dict.get<scalar>("dx");
    if (!(dx_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'dx' (particle spacing) must be positive, found "
            << dx_ << exit(FatalIOError);
    }

    cloudName_ = dict.getOrDefault<word>("cloudName", "particles");
    logInterval_ = dict.getOrDefault<label>("logInterval", 100);
    if (logInterval_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'logInterval' must be >= 1, found " << logInterval_
            << exit(FatalIOError);
    }
    minParticlesPerThread_ =
        dict.getOrDefault<label>("minParticlesPerThread", 1000);
    if (minParticlesPerThread_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'minParticlesPerThread' must be >= 1, found "
            << minParticlesPerThread_ << exit(FatalIOError);
    }
    maxDensityVariation_ =
        dict.getOrDefault<scalar>("maxDensityVariation", 0.5);
    if (!(maxDensityVariation_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'maxDensityVariation' (the largest |rho/rho0 - 1|"
            << " before a step counts as a blow-up) must be positive, found "
            << maxDensityVariation_ << exit(FatalIOError);
    }

    // An absent kernel block: its defaults, named as the block would be
    dictionary emptyDict;
    emptyDict.name() = dict.name() + ".kernel";

    kernel_ = kernel::New
    (
        dict.found("kernel") ? dict.subDict("kernel") : emptyDict,
        D
    );
    h_ = kernel_->hdx()*dx_;

    const dictionary& fluid = dict.subDict("fluid");
    eos_ = equationOfState::New(fluid.subDict("equationOfState"));
    viscosity_ = viscosityModel::New(fluid.subDict("viscosity"));

    // Optional model dictionaries: an absent one is added to sphProperties
    // with its default type, so that the model's dictionary reference stays
    // valid for the run
    diffusion_ =
        selectModel<densityDiffusion>(dict_, "densityDiffusion", "none");
    walls_ = selectModel<wallBoundary>(dict_, "walls", "adami");
    timeScheme_ =
        selectModel<timeScheme>(dict_, "timeScheme", "kickDriftKick");
    shifting_ = selectModel<particleShifting>(dict_, "shifting", "none");

    if (dict.found("kernelCorrection"))
    {
        const dictionary& kc = dict.subDict("kernelCorrection");
        dictionaryCheck::allowOnly(kc, {"continuity", "momentum"});
        kgcContinuity_ = kc.getOrDefault<bool>("continuity", false);
        kgcMomentum_ = kc.getOrDefault<bool>("momentum", false);
    }
    tic_ = dict.getOrDefault<bool>("tensileInstabilityControl", false);

    // Gravity, OpenFOAM's constant/g: required (a missing or unreadable
    // file must not turn gravity off); g (0 0 0) for a scene without it
    g_ = vec::zero();
    {
        const fileName gFile(runTime_.path()/runTime_.constant()/"g");
        dictionary gDict;
        if (!dictionaryCheck::preRead(gFile, gDict))
        {
            FatalErrorInFunction
                << "Cannot read the gravity file " << gFile << nl
                << "    Every case needs constant/g (OpenFOAM's"
                << " uniformDimensionedVectorField), e.g." << nl
                << "        dimensions [0 1 -2 0 0 0 0];" << nl
                << "        value      (0 -9.81 0);" << nl
                << "    with value (0 0 0) for a scene without gravity."
                << exit(FatalError);
        }
        IOobject gIO
        (
            "g",
            runTime_.constant(),
            runTime_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        );
        if (!gIO.typeHeaderOk<uniformDimensionedVectorField>(true))
        {
            FatalIOErrorInFunction(gDict)
                << "File " << gFile << " is not a readable"
                << " uniformDimensionedVectorField (its FoamFile header must"
                << " say class uniformDimensionedVectorField; object g)"
                << exit(FatalIOError);
        }
        if (!gDict.found("value"))
        {
            FatalIOErrorInFunction(gDict)
                << "Entry 'value' not found in " << gFile
                << exit(FatalIOError);
        }
        dictionaryCheck::allowOnly(gDict, {"dimensions", "value"});
        const uniformDimensionedVectorField gField(gIO);
        const vector g(gField.value());
        for (int d = 0; d < D; ++d) g_[d] = g[d];
        if (D == 2 && std::abs(g.z()) > 0)
        {
            FatalErrorInFunction
                << "A 2D case needs g in the x-y plane, found " << g
                << " in " << gField.objectPath() << exit(FatalError);
        }
    }

    gravityRampTime_ = dict.getOrDefault<scalar>("gravityRampTime", 0);
    if (gravityRampTime_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'gravityRampTime' must be >= 0, found "
            << gravityRampTime_ << exit(FatalIOError);
    }

    // Domain and periodic directions
    for (int d = 0; d < D; ++d) box_.periodic[d] = false;
    if (dict.found("domain"))
    {
        const dictionary& dd = dict.subDict("domain");
        dictionaryCheck::allowOnly(dd, {"min", "max", "periodic"});
        const vector lo(dd.get<vector>("min"));
        const vector hi(dd.get<vector>("max"));
        for (int d = 0; d < D; ++d)
        {
            box_.lo[d] = lo[d];
            box_.hi[d] = hi[d];
            if (!(hi[d] > lo[d]))
            {
                FatalIOErrorInFunction(dd)
                    << "Entry 'max' must exceed 'min' in every direction: "
                    << lo << " " << hi << exit(FatalIOError);
            }
        }
        const wordList periodic
        (
            dd.getOrDefault<wordList>("periodic", wordList())
        );
        for (const word& w : periodic)
        {
            const int d = (w == "x" ? 0 : w == "y" ? 1 : w == "z" ? 2 : -1);
            if (d < 0 || d >= D)
            {
                FatalIOErrorInFunction(dd)
                    << "Entry 'periodic': unknown direction " << w
                    << " (valid: x y" << (D == 3 ? " z" : "") << ")"
                    << exit(FatalIOError);
            }
            box_.periodic[d] = true;
        }
        userDomain_ = true;
    }

    // Time-step controls from system/controlDict
    const dictionary& cd = runTime_.controlDict();
    adjustTimeStep_ = cd.getOrDefault<bool>("adjustTimeStep", true);
    maxCo_ = cd.getOrDefault<scalar>("maxCo", 0.2);
    maxDeltaT_ = cd.getOrDefault<scalar>("maxDeltaT", GREAT);
    if (!(maxCo_ > 0))
    {
        FatalIOErrorInFunction(cd)
            << "Entry 'maxCo' must be positive, found " << maxCo_
            << exit(FatalIOError);
    }

    // VTK output from system/controlDict: writeVTK yes writes
    // VTK/lagrangian/<cloud>/<cloud>_<timeIndex>.vtp (and its .vtp.series)
    // at every write time, like foamToVTK (Foam::SPH::vtkCloudWriter);
    // vtkFormat binary (zlib-compressed, the default) or ascii
    writeVTK_ = cd.getOrDefault<bool>("writeVTK", false);
    const word vtkFormat(cd.getOrDefault<word>("vtkFormat", "binary"));
    if (vtkFormat != "binary" && vtkFormat != "ascii")
    {
        FatalIOErrorInFunction(cd)
            << "Entry 'vtkFormat': unknown format " << vtkFormat
            << " (valid: binary ascii)" << exit(FatalIOError);
    }
    vtkAscii_ = (vtkFormat == "ascii");

    dictionary::writeOptionalEntries = writeOptional;
    InfoErr<< endl;
}


template<int D>
void Foam::SPH::sphSystemD<D>::readParticles()
{
    const word instance(runTime_.timeName());
    const fileName dir(runTime_.path()/instance/cloudIO::cloudDir(cloudName_));

    const vectorField pos(cloudIO::readPositions(dir/"positions"));
    const label n = pos.size();

    ps_.resize(n);
    ps_.nOwned = n;

    for (label i = 0; i < n; ++i)
    {
        for (int d = 0; d < D; ++d) ps_.x[i][d] = pos[i][d];
    }
    if (n)
    {
        scalar zLo = pos[0].z(), zHi = pos[0].z();
        for (label i = 0; i < n; ++i)
        {
            zLo = std::min(zLo, pos[i].z());
            zHi = std::max(zHi, pos[i].z());
        }
        const bool planar =
            zHi - zLo <= 1e-9*std::max(1.0, std::abs(zLo));
        if (D == 2 && !planar)
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'dimension' is 2, but the particles of "
                << dir/"positions" << " span z = " << zLo << " to " << zHi
                << ": a 2D case needs every particle in one z plane"
                << " (set dimension 3 for a 3D set-up)" << exit(FatalIOError);
        }
        if (D == 3 && planar && n > 1)
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'dimension' is 3, but every particle of "
                << dir/"positions" << " lies in the plane z = " << zLo
                << ": a 2D set-up (set dimension 2, or make the particles"
                << " for 3D)" << exit(FatalIOError);
        }
        zPlane_ = pos[0].z();
    }

    // A time directory written by sphFoam (it has uniform/time) must be
    // complete: a missing field there is an error, not a default.  type and
    // rho are required in any start time (without them every wall particle
    // would become fluid and a hydrostatic set-up would be lost); U, mass
    // and origId are optional, and the log says which defaults are used.
    const bool restart = isFile(runTime_.path()/instance/"uniform"/"time");
    wordList defaulted;

    labelField type;
    if (cloudIO::readField(runTime_, instance, cloudName_, "type", type, n, true))
    {
        for (label i = 0; i < n; ++i)
        {
            if (type[i] != fluidParticle && type[i] != wallParticle)
            {
                FatalErrorInFunction
                    << "Field " << dir/"type" << ": particle " << i
                    << " has type " << type[i]
                    << " (0 = fluid, 1 = wall)" << exit(FatalError);
            }
            ps_.type[i] = std::uint8_t(type[i]);
        }
    }

    scalarField rho;
    cloudIO::readField(runTime_, instance, cloudName_, "rho", rho, n, true);
    for (label i = 0; i < n; ++i) ps_.rho[i] = rho[i];

    scalarField mass;
    if (cloudIO::readField(runTime_, instance, cloudName_, "mass", mass, n, restart))
    {
        for (label i = 0; i < n; ++i) ps_.m[i] = mass[i];
    }
    else
    {
        const scalar V = std::pow(dx_, D);
        for (label i = 0; i < n; ++i) ps_.m[i] = ps_.rho[i]*V;
        defaulted.append("mass = rho dx^" + Foam::name(D));
    }

    vectorField U;
    if (cloudIO::readField(runTime_, instance, cloudName_, "U", U, n, restart))
    {
        for (label i = 0; i < n; ++i)
        {
            for (int d = 0; d < D; ++d) ps_.U[i][d] = U[i][d];
        }
    }
    else
    {
        defaulted.append("U = 0");
    }

    labelField id;
    if (cloudIO::readField(runTime_, instance, cloudName_, "origId", id, n, restart))
    {
        for (label i = 0; i < n; ++i) ps_.id[i] = id[i];
    }
    else
    {
        for (label i = 0; i < n; ++i) ps_.id[i] = i;
        defaulted.append("origId = index");
    }
    if (defaulted.size())
    {
        Info<< "Optional particle fields not in " << dir << ": "
            << flatOutput(defaulted) << endl;
    }

    // Rates of the last step, for an exact restart of kickDriftKick
    ps_.addVector("dUdt");
    ps_.addScalar("dRhodt");
    ps_.addScalar("V");
    if (timeScheme_->ratesInState())
    {
        vectorField a;
        scalarField dr;
        if
        (
            cloudIO::readField(runTime_, instance, cloudName_, "dUdt", a, n, false)
         && cloudIO::readField(runTime_, instance, cloudName_, "dRhodt", dr, n, false)
        )
        {
            auto& av = ps_.vectorField("dUdt");
            auto& rv = ps_.scalarField("dRhodt");
            for (label i = 0; i < n; ++i)
            {
                for (int d = 0; d < D; ++d) av[i][d] = a[i][d];
                rv[i] = dr[i];
            }
            ratesFromRestart_ = true;
        }
    }

    for (label i = 0; i < n; ++i) ps_.Uw[i] = ps_.U[i];
}


template<int D>
void Foam::SPH::sphSystemD<D>::checkInput()
{
    const fileName dir
    (
        runTime_.path()/runTime_.timeName()/cloudIO::cloudDir(cloudName_)
    );
    const label n = ps_.nOwned;
    const label nf = ps_.nFluid();

    if (nf == 0)
    {
        FatalErrorInFunction
            << "No fluid particles in " << dir << exit(FatalError);
    }

    const scalar rho0 = eos_->rho0();
    for (label i = 0; i < n; ++i)
    {
        if (!(ps_.m[i] > 0) || !(ps_.rho[i] > 0))
        {
            FatalErrorInFunction
                << "Particle " << ps_.id[i] << " in " << dir
                << " has a non-positive mass or density" << exit(FatalError);
        }
        bool finite = std::isfinite(ps_.m[i]) && std::isfinite(ps_.rho[i]);
        for (int d = 0; d < D; ++d)
        {
            finite = finite
                && std::isfinite(ps_.x[i][d]) && std::isfinite(ps_.U[i][d]);
        }
        if (!finite)
        {
            FatalErrorInFunction
                << "Particle " << ps_.id[i] << " in " << dir
                << " has a position, velocity, mass or density that is not"
                << " finite" << exit(FatalError);
        }
        // The blow-up criterion applies to the start state too: a density
        // that far from rho0 is a set-up for another fluid (or rho0 changed
        // after the set-up)
        if
        (
            ps_.type[i] == fluidParticle
         && std::abs(ps_.rho[i]/rho0 - 1) > maxDensityVariation_
        )
        {
            FatalIOErrorInFunction(dict_)
                << "Fluid particle " << ps_.id[i] << " of " << dir/"rho"
                << " has rho = " << ps_.rho[i] << ", but entry 'rho0' of "
                << dict_.objectPath() << " is " << rho0 << ": |rho/rho0 - 1| = "
                << std::abs(ps_.rho[i]/rho0 - 1) << " exceeds"
                << " maxDensityVariation " << maxDensityVariation_ << nl
                << "    (was rho0 changed after the set-up? Set the particles"
                << " up again, e.g. with sphSetParticles)"
                << exit(FatalIOError);
        }
    }

    // Default domain: the particles' box grown by 25 % of its extent
    if (!userDomain_)
    {
        for (int d = 0; d < D; ++d)
        {
            double lo = GREAT, hi = -GREAT;
            for (label i = 0; i < n; ++i)
            {
                lo = std::min(lo, ps_.x[i][d]);
                hi = std::max(hi, ps_.x[i][d]);
            }
            const double ext = std::max(hi - lo, 10*dx_);
            box_.lo[d] = lo - 0.25*ext;
            box_.hi[d] = hi + 0.25*ext;
        }
    }
    Info<< "Domain "
        << (
               userDomain_
             ? "(entry 'domain' of constant/sphProperties)"
             : "(default: the particles' box grown by 25 % of its extent;"
               " set 'domain' in constant/sphProperties to change it)"
           )
        << ": (";
    for (int d = 0; d < D; ++d) Info<< (d ? " " : "") << box_.lo[d];
    Info<< ") to (";
    for (int d = 0; d < D; ++d) Info<< (d ? " " : "") << box_.hi[d];
    Info<< "); particles that leave it are removed and counted" << endl;

    const auto boxString = [this]()
    {
        OStringStream os;
        os  << "(";
        for (int d = 0; d < D; ++d) os << (d ? " " : "") << box_.lo[d];
        os  << ") to (";
        for (int d = 0; d < D; ++d) os << (d ? " " : "") << box_.hi[d];
        os  << ")";
        return os.str();
    };
    for (label i = 0; i < n; ++i)
    {
        for (int d = 0; d < D; ++d)
        {
            if (ps_.x[i][d] < box_.lo[d] || ps_.x[i][d] > box_.hi[d])
            {
                OStringStream xs;
                xs  << "(";
                for (int e = 0; e < D; ++e) xs << (e ? " " : "") << ps_.x[i][e];
                xs  << ")";
                FatalIOErrorInFunction(dict_)
                    << "Particle " << ps_.id[i] << " at " << xs.str().c_str()
                    << " in " << dir/"positions"
                    << " lies outside the domain " << boxString().c_str()
                    << " given by entry 'domain' of " << dict_.objectPath()
                    << exit(FatalIOError);
            }
        }
    }

    // The particles' spacing must be dx: the median distance to the nearest
    // neighbour (over the fluid) within 25 % of dx; two particles at one
    // position are refused
    {
        cellList<D> cl;
        const double R = 1.5*dx_;
        cl.build(ps_.x, n, R);
        std::vector<double> nearest;
        nearest.reserve(nf);
        for (label i = 0; i < n; ++i)
        {
            double best = R*R;
            label jBest = -1;
            cl.forNeighbours
            (
                ps_.x[i], ps_.x,
                [&](const label j, const vec&, const double r2)
                {
                    if (j != i && r2 < best) { best = r2; jBest = j; }
                }
            );
            if (jBest >= 0 && best <= sqr(1e-6*dx_))
            {
                OStringStream xs;
                xs  << "(";
                for (int e = 0; e < D; ++e) xs << (e ? " " : "") << ps_.x[i][e];
                xs  << ")";
                FatalErrorInFunction
                    << "Particles " << ps_.id[i] << " and " << ps_.id[jBest]
                    << " of " << dir/"positions" << " are at the same"
                    << " position " << xs.str().c_str() << " (closer than 1e-6 dx)"
                    << exit(FatalError);
            }
            if (ps_.type[i] == fluidParticle)
            {
                nearest.push_back(std::sqrt(best));
            }
        }
        if (nearest.size())
        {
            std::nth_element
            (
                nearest.begin(), nearest.begin() + nearest.size()/2,
                nearest.end()
            );
            const double spacing = nearest[nearest.size()/2];
            if (spacing < 0.75*dx_ || spacing > 1.25*dx_)
            {
                FatalIOErrorInFunction(dict_)
                    << "Entry 'dx' " << dx_ << " of " << dict_.objectPath()
                    << " does not match the particles of " << dir/"positions"
                    << ": the median distance between neighbouring fluid"
                    << " particles is "
                    << (spacing >= R*(1 - 1e-12) ? "above " : "")
                    << spacing << " (" << spacing/dx_ << " dx)" << nl
                    << "    (was dx changed after the set-up? Set the"
                    << " particles up again with the new dx)"
                    << exit(FatalIOError);
            }
        }
    }

    // Fluid particles must not sit inside the wall: none may be closer than
    // dx/2 to a wall particle
    {
        cellList<D> cl;
        cl.build(ps_.x, n, dx_);
        for (label i = 0; i < n; ++i)
        {
            if (ps_.type[i] != fluidParticle) continue;
            cl.forNeighbours
            (
                ps_.x[i], ps_.x,
                [&](const label j, const vec&, const double r2)
                {
                    if
                    (
                        ps_.type[j] == wallParticle
                     && r2 < 0.25*dx_*dx_*(1 - 1e-9)
                    )
                    {
                        FatalErrorInFunction
                            << "Fluid particle " << ps_.id[i]
                            << " lies inside the wall (closer than dx/2 to"
                            << " wall particle " << ps_.id[j] << ") in "
                            << dir << exit(FatalError);
                    }
                }
            );
        }
    }

    setSoundSpeed();
}


template<int D>
void Foam::SPH::sphSystemD<D>::setSoundSpeed()
{
    const scalar gMag = mag(g_);

    // Fluid height along g and the initial largest speed
    scalar H = 0;
    scalar U0 = 0;
    label iFast = -1;
    {
        double lo = GREAT, hi = -GREAT;
        for (label i = 0; i < ps_.nOwned; ++i)
        {
            if (ps_.type[i] != fluidParticle) continue;
            if (gMag > 0)
            {
                const double s = -dot(ps_.x[i], g_)/gMag;
                lo = std::min(lo, s);
                hi = std::max(hi, s);
            }
            if (mag(ps_.U[i]) > U0)
            {
                U0 = mag(ps_.U[i]);
                iFast = i;
            }
        }
        if (gMag > 0) H = hi - lo + dx_;
    }

    // A given c0 too small for the fastest start velocity: name the
    // particle (the equation of state only knows the speed)
    const dictionary& eosDict = eos_->dict();
    if
    (
        iFast >= 0
     && eosDict.found("c0") && !eosDict.found("Ma") && !eosDict.found("Uref")
     && U0 >= std::sqrt(2*gMag*H)
     && eos_->c0() < 10*U0*(1 - 1e-12)
    )
    {
        FatalIOErrorInFunction(eosDict)
            << "Speed of sound c0 = " << eos_->c0() << " m/s is too small for"
            << " the start velocity: fluid particle " << ps_.id[iFast]
            << " of " << runTime_.path()/runTime_.timeName()
              /cloudIO::cloudDir(cloudName_)/"U"
            << " has |U| = " << U0 << " m/s (Mach " << U0/eos_->c0()
            << "; the limit is 0.1): raise c0 to at least " << 10*U0
            << ", or check that velocity" << exit(FatalIOError);
    }

    eos_->resolveSoundSpeed(gMag, H, U0);
}


template<int D>
void Foam::SPH::sphSystemD<D>::updateNeighbours()
{
    const double R = kernel_->support(h_);

    if (box_.any()) wrapPeriodic(ps_, box_);

    // Reorder the owned particles in cell order, then add the halos
    // Reorder the owned particles in cell order every reorderInterval
    // evaluations (the cell list is rebuilt every time; between reorders it
    // indexes the nearly sorted particles through its order()), then add the
    // halos
    ps_.clearHalos();
    cells_.build(ps_.x, ps_.nOwned, R);
    const bool reorder = (evaluations_++ % reorderInterval == 0);
    if (reorder) ps_.permute(cells_.order());
    if (box_.any())
    {
        makePeriodicHalos(ps_, box_, R);
        cells_.build(ps_.x, ps_.size(), R);
    }
    else if (reorder)
    {
        cells_.markSorted();
    }
}


template<int D>
void Foam::SPH::sphSystemD<D>::updateState()
{
    eos_->correct(ps_.rho, ps_.p, ps_.nOwned);

    const label n = ps_.nOwned;
    std::vector<double>& V = ps_.scalarField("V");
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (ps_.type[i] == fluidParticle) ps_.Uw[i] = ps_.U[i];
        // Volumes once per evaluation, not a division per pair
        V[i] = ps_.m[i]/ps_.rho[i];
    }
    if (ps_.size() > ps_.nOwned) ps_.updateHalos();
}


template<int D>
Foam::SPH::evaluationState<D> Foam::SPH::sphSystemD<D>::state()
{
    return evaluationState<D>
    {
        ps_, h_, dx_, eos_->c0(), eos_->rho0(), gravityNow(),
        walls_->evolvesDensity()
    };
}


template<int D>
Foam::SPH::schemeModels Foam::SPH::sphSystemD<D>::models() const
{
    return schemeModels
    {
        eos_(), viscosity_(), diffusion_(), walls_(), shifting_(),
        kgcContinuity_, kgcMomentum_, tic_
    };
}


template<int D>
void Foam::SPH::sphSystemD<D>::passes(const bool rates)
{
    const evaluationState<D> s(state());
    const schemeModels mod(models());
    visitKernel<D>
    (
        kernel_(), h_,
        [&](const auto& K) { evaluatePasses<D>(K, mod, s, cells_, rates); }
    );
}


template<int D>
void Foam::SPH::sphSystemD<D>::evaluate()
{
    updateNeighbours();
    updateState();
    passes(true);
}


template<int D>
Foam::label Foam::SPH::sphSystemD<D>::checkState() const
{
    const double rho0 = eos_->rho0();
    const double maxVar = maxDensityVariation_;
    const label n = ps_.nOwned;
    // The first bad particle (lowest index), as the serial scan would give
    label first = n;
    #pragma omp parallel for schedule(static) reduction(min: first)
    for (label i = 0; i < n; ++i)
    {
        bool ok = std::isfinite(ps_.rho[i])
            && std::abs(ps_.rho[i]/rho0 - 1) <= maxVar;
        for (int d = 0; d < D; ++d)
        {
            ok = ok && std::isfinite(ps_.x[i][d]) && std::isfinite(ps_.U[i][d]);
        }
        if (!ok) first = std::min(first, i);
    }
    return first < n ? first : -1;
}


template<int D>
void Foam::SPH::sphSystemD<D>::wallGuard()
{
    const schemeModels mod(models());
    visitKernel<D>
    (
        kernel_(), h_,
        [&](const auto& K) { wallGuardPass<D>(K, mod, ps_, cells_, dx_); }
    );
}


template<int D>
void Foam::SPH::sphSystemD<D>::removeEscaped()
{
    const label n = ps_.nOwned;
    label nOut = 0;
    #pragma omp parallel for schedule(static) reduction(+: nOut)
    for (label i = 0; i < n; ++i)
    {
        nOut += escaped(ps_.x[i]);
    }
    if (nOut)
    {
        std::vector<bool> keep(n, true);
        for (label i = 0; i < n; ++i) keep[i] = !escaped(ps_.x[i]);
        ps_.compact(keep);
        nRemoved_ += nOut;
        Info<< "Removed " << nOut << " particles that left the domain"
            << " (total removed " << nRemoved_ << ")" << endl;
        if (ps_.nFluid() == 0)
        {
            FatalErrorInFunction
                << "Every fluid particle has left the domain"
                << exit(FatalError);
        }
    }
}


template<int D>
void Foam::SPH::sphSystemD<D>::buildSearch(cellList<D>& cl) const
{
    cl.build(ps_.x, ps_.size(), kernel_->support(h_));
}


template<int D>
template<class K>
void Foam::SPH::sphSystemD<D>::wallForceLoop
(
    const K& kern,
    const boundBox& box,
    const point& CofR,
    vector& Fp,
    vector& Fv,
    vector& Mp,
    vector& Mv,
    label& nWall
) const
{
    cellList<D> cl;
    buildSearch(cl);

    // The force of fluid f on wall w is minus m_f times the pair terms of
    // the momentum equation of f (the pressure term's symmetric sum, the
    // viscosity's pair acceleration with the wall velocity Uw_w)
    const evaluationState<D> s
    {
        const_cast<particleSet<D>&>(ps_), h_, dx_, eos_->c0(), eos_->rho0(),
        g_, walls_->evolvesDensity()
    };
    visitType<viscosityTypes>
    (
        viscosity_(),
        [&](const auto& vm)
        {
            typedef typename std::decay_t<decltype(vm)>::template term<D> vTerm;
            const vTerm viscous(vm, s);
            for (label w = 0; w < ps_.nOwned; ++w)
            {
                if (ps_.type[w] != wallParticle) continue;
                point xw(Zero);
                for (int d = 0; d < D; ++d) xw[d] = ps_.x[w][d];
                if (!box.contains(xw)) continue;     // 2D: the box spans z = 0
                ++nWall;

                const double pw = ps_.p[w];
                const double Vw = ps_.m[w]/ps_.rho[w];
                vec fp = vec::zero(), fv = vec::zero();
                cl.forNeighbours
                (
                    ps_.x[w], ps_.x,
                    [&](const label f, const vec& rwf, const double r2)
                    {
                        if (ps_.type[f] != fluidParticle) return;
                        pairGeometry<D> g;
                        g.j = w;
                        g.rij = -1.0*rwf;                 // x_f - x_w
                        g.r2 = r2;
                        g.r = std::sqrt(r2);
                        g.F = kern.F(g.r);
                        g.Vj = Vw;
                        g.FV = g.F*Vw;
                        const double mf = ps_.m[f];
                        const double rhof = ps_.rho[f];
                        fp += (mf/rhof)*pressureGradientTerm<D>::pairSum
                        (
                            ps_.p[f], pw, g.FV, g.rij
                        );
                        if constexpr (!std::is_same<vTerm, emptyTerm<D>>::value)
                        {
                            fv -= mf*viscous.pairAcceleration(ps_.U[f], rhof, g);
                        }
                    }
                );

                vector Fpw(Zero), Fvw(Zero);
                for (int d = 0; d < D; ++d)
                {
                    Fpw[d] = fp[d];
                    Fvw[d] = fv[d];
                }
                Fp += Fpw;
                Fv += Fvw;
                Mp += (xw - CofR) ^ Fpw;
                Mv += (xw - CofR) ^ Fvw;
            }
        }
    );
}


template<int D>
Foam::vector Foam::SPH::sphSystemD<D>::gravity() const
{
    vector g(Zero);
    for (int d = 0; d < D; ++d) g[d] = g_[d];
    return g;
}


template<int D>
Foam::scalar Foam::SPH::sphSystemD<D>::fluidMass() const
{
    double M = 0;
    for (label i = 0; i < ps_.nOwned; ++i)
    {
        if (ps_.type[i] == fluidParticle) M += ps_.m[i];
    }
    return M;
}


template<int D>
void Foam::SPH::sphSystemD<D>::sampleFluid
(
    const UList<point>& points,
    scalarField& gamma,
    scalarField& p,
    scalarField& rho,
    vectorField& U
) const
{
    const label np = points.size();
    gamma.setSize(np);
    p.setSize(np);
    rho.setSize(np);
    U.setSize(np);

    cellList<D> cl;
    buildSearch(cl);

    visitKernel<D>
    (
        kernel_(), h_,
        [&](const auto& K)
        {
            #pragma omp parallel for schedule(dynamic, 64)
            for (label pi = 0; pi < np; ++pi)
            {
                vec xp;
                for (int d = 0; d < D; ++d) xp[d] = points[pi][d];
                double sW = 0, sP = 0, sR = 0;
                vec sU = vec::zero();
                cl.forNeighbours
                (
                    xp, ps_.x,
                    [&](const label j, const vec&, const double r2)
                    {
                        if (ps_.type[j] != fluidParticle) return;
                        const double w =
                            K.W(std::sqrt(r2))*ps_.m[j]/ps_.rho[j];
                        sW += w;
                        sP += w*ps_.p[j];
                        sR += w*ps_.rho[j];
                        sU += w*ps_.U[j];
                    }
                );
                gamma[pi] = sW;
                p[pi] = sW > 0 ? sP/sW : 0;
                rho[pi] = sW > 0 ? sR/sW : 0;
                vector u(Zero);
                if (sW > 0)
                {
                    for (int d = 0; d < D; ++d) u[d] = sU[d]/sW;
                }
                U[pi] = u;
            }
        }
    );
}


template<int D>
Foam::label Foam::SPH::sphSystemD<D>::wallForce
(
    const boundBox& box,
    const point& CofR,
    vector& pressureForce,
    vector& viscousForce,
    vector& pressureMoment,
    vector& viscousMoment
) const
{
    pressureForce = Zero;
    viscousForce = Zero;
    pressureMoment = Zero;
    viscousMoment = Zero;
    label nWall = 0;
    point c(CofR);
    if (D == 2) c.z() = 0;
    visitKernel<D>
    (
        kernel_(), h_,
        [&](const auto& K)
        {
            this->wallForceLoop
            (
                K, box, c, pressureForce, viscousForce,
                pressureMoment, viscousMoment, nWall
            );
        }
    );
    return nWall;
}


template<int D>
void Foam::SPH::sphSystemD<D>::fluidEnergies
(
    scalar& kinetic,
    scalar& potential,
    scalar& internal
) const
{
    const equationOfState& eos = eos_();
    double K = 0, P = 0, E = 0;
    for (label i = 0; i < ps_.nOwned; ++i)
    {
        if (ps_.type[i] != fluidParticle) continue;
        const double m = ps_.m[i];
        K += 0.5*m*magSqr(ps_.U[i]);
        P -= m*dot(g_, ps_.x[i]);
        E += m*eos.internalEnergy(ps_.rho[i]);
    }
    kinetic = K;
    potential = P;
    internal = E;
}


template<int D>
typename Foam::SPH::sphSystemD<D>::vec
Foam::SPH::sphSystemD<D>::gravityNow() const
{
    const scalar t = runTime_.value();
    if (gravityRampTime_ > 0 && t < gravityRampTime_)
    {
        // Adami, Hu & Adams (2012): g(t) = g (sin((t/tr - 1/2) pi) + 1)/2
        const scalar f =
            0.5*(std::sin((t/gravityRampTime_ - 0.5)*M_PI) + 1);
        return f*g_;
    }
    return g_;
}


template<int D>
Foam::scalar Foam::SPH::sphSystemD<D>::maxSpeed() const
{
    double umax = 0;
    #pragma omp parallel for schedule(static) reduction(max: umax)
    for (label i = 0; i < ps_.nOwned; ++i)
    {
        if (ps_.type[i] == fluidParticle)
        {
            umax = std::max(umax, magSqr(ps_.U[i]));
        }
    }
    return std::sqrt(umax);
}


template<int D>
void Foam::SPH::sphSystemD<D>::writeState
(
    const particleSet<D>& ps,
    const scalar t,
    const word& timeName,
    const label timeIndex,
    const scalar dt
) const
{
    const fileName tmp(cloudIO::writingDir(runTime_, timeName));

    // OpenFOAM's streams stop the run with an IOerror from inside a write
    // that fails (a full disk): caught, so that the unfinished directory is
    // removed and the cause named; the committed time directories are
    // untouched
    const bool throwing = FatalError.throwExceptions(true);
    const bool ioThrowing = FatalIOError.throwExceptions(true);
    try
    {
        if (isDir(runTime_.path()/tmp)) rmDir(runTime_.path()/tmp);
        mkDir(runTime_.path()/tmp/cloudIO::cloudDir(cloudName_));

        const label n = ps.nOwned;
        vectorField pos(n), U(n);
        scalarField rho(n), p(n), m(n);
        labelField type(n), id(n);
        // Packing into OpenFOAM fields: every particle on its own
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            vector xi(Zero), ui(Zero);
            for (int d = 0; d < D; ++d)
            {
                xi[d] = ps.x[i][d];
                ui[d] = ps.U[i][d];
            }
            if (D == 2) xi.z() = zPlane_;
            pos[i] = xi;
            U[i] = ui;
            rho[i] = ps.rho[i];
            p[i] = ps.p[i];
            m[i] = ps.m[i];
            type[i] = ps.type[i];
            id[i] = ps.id[i];
        }

        cloudIO::writeCloud
        (
            runTime_, tmp, timeName, cloudName_, pos, U, rho, p, m, type, id
        );

        if (timeScheme_->ratesInState())
        {
            const auto ia = ps.vectors.find("dUdt");
            const auto ir = ps.scalars.find("dRhodt");
            if (ia != ps.vectors.end() && ir != ps.scalars.end())
            {
                vectorField a(n, Zero);
                scalarField dr(n);
                #pragma omp parallel for schedule(static)
                for (label i = 0; i < n; ++i)
                {
                    for (int d = 0; d < D; ++d) a[i][d] = ia->second[i][d];
                    dr[i] = ir->second[i];
                }
                cloudIO::writeField(runTime_, tmp, timeName, cloudName_, "dUdt", a);
                cloudIO::writeField(runTime_, tmp, timeName, cloudName_, "dRhodt", dr);
            }
        }

    cloudIO::writeTimeDict(runTime_, tmp, t, timeName, timeIndex, dt);
    }
    catch (const Foam::error& err)
    {
        const int errNo = errno;
        FatalError.throwExceptions(throwing);
        FatalIOError.throwExceptions(ioThrowing);
        errno = errNo;
        cloudIO::writeFailed(runTime_.path()/tmp, runTime_.path()/tmp, err.message());
    }
    FatalError.throwExceptions(throwing);
    FatalIOError.throwExceptions(ioThrowing);
    cloudIO::commit(runTime_, timeName);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<int D>
void Foam::SPH::sphSystemD<D>::initialise()
{
    readParticles();
    checkInput();

    #ifdef _OPENMP
    // A thread's share of a small system's step is shorter than waking it
    // costs, and with a busy core one descheduled thread stalls every
    // parallel loop (a hundredfold slow-down measured on 2000 particles)
    const int maxThreads = omp_get_max_threads();
    const int nThreads = std::max
    (
        1,
        std::min(maxThreads, int(ps_.nOwned/minParticlesPerThread_))
    );
    if (nThreads < maxThreads)
    {
        omp_set_num_threads(nThreads);
    }
    #else
    const int maxThreads = 1, nThreads = 1;
    #endif

    Info<< "SPH system: " << D << "D, " << ps_.nOwned << " particles ("
        << ps_.nFluid() << " fluid, " << ps_.nOwned - ps_.nFluid()
        << " wall)" << nl
        << "    kernel " << kernel_->type() << ", h = " << h_
        << " m (h/dx = " << kernel_->hdx() << "), support "
        << kernel_->support(h_) << " m" << nl
        << "    equation of state " << eos_->type() << ", rho0 = "
        << eos_->rho0() << ", c0 = " << eos_->c0() << nl
        << "    viscosity " << viscosity_->type()
        << ", density diffusion " << diffusion_->type()
        << ", walls " << walls_->type()
        << ", time scheme " << timeScheme_->type()
        << ", shifting " << shifting_->type()
        << ", kernel correction (continuity " << kgcContinuity_
        << ", momentum " << kgcMomentum_ << ")"
        << ", tensile instability control " << tic_ << nl
        << "    gravity (";
    for (int d = 0; d < D; ++d) Info<< (d ? " " : "") << g_[d];
    Info<< ")" << nl
        << "    threads " << nThreads << " of " << maxThreads;
    if (nThreads < maxThreads)
    {
        Info<< " (fewer than minParticlesPerThread "
            << minParticlesPerThread_ << " particles per thread)";
    }
    Info<< endl;

    // Rates of the initial state (the kickDriftKick scheme needs them)
    if (ratesFromRestart_)
    {
        updateNeighbours();
        updateState();
        passes(false);
        Info<< "    rates of the last step read from the restart time" << endl;
    }
    else
    {
        evaluate();
    }

    nThreads_ = nThreads;
    startFluidMass_ = fluidMass();
    startWall_ = clock_.elapsedTime();
    lastReportWall_ = startWall_;
    lastReportCpu_ = processCpuTime();
}


template<int D>
Foam::scalar Foam::SPH::sphSystemD<D>::stableDeltaT() const
{
    const double c0 = eos_->c0();
    const double umax = maxSpeed();
    const auto ia = ps_.vectors.find("dUdt");
    double amax = 0;
    if (ia != ps_.vectors.end())
    {
        for (label i = 0; i < ps_.nOwned; ++i)
        {
            if (ps_.type[i] == fluidParticle)
            {
                amax = std::max(amax, magSqr(ia->second[i]));
            }
        }
    }
    amax = std::sqrt(amax);

    double dt = maxCo_*h_/(c0 + umax);
    dt = std::min(dt, viscosity_->maxDeltaT(h_));
    if (amax > 0)
    {
        dt = std::min(dt, 0.25*std::sqrt(h_/amax));
    }
    return std::min(dt, maxDeltaT_);
}


template<int D>
void Foam::SPH::sphSystemD<D>::evolve()
{
    const scalar dt = runTime_.deltaTValue();

    backup_.copyFrom(ps_);
    backupTime_ = runTime_.value() - dt;

    timeScheme_->step
    (
        ps_, [this]() { evaluate(); }, dt, walls_->evolvesDensity()
    );

    if (shifting_->needsKernelSums())
    {
        const shiftingStep step
        {
            dt, h_, dx_, shifting_->globalVelocity() ? maxSpeed() : 0
        };
        shifting_->shift(ps_, step);
    }

    ++step_;
    particleSteps_ += ps_.nFluid();

    const label bad = checkState();
    if (bad >= 0)
    {
        // The state before this step is the last good one.  It is written
        // to its own time directory, unless that is the start time (whose
        // files are the run's input and stay untouched) or this run wrote
        // it already at a write time
        const word tn(runTime_.timeName(backupTime_));
        const label backupIndex = runTime_.timeIndex() - 1;
        OStringStream where;
        if (tn == startTimeName_ || backupIndex == runTime_.startTimeIndex())
        {
            where
                << "is the start time " << startTimeName_
                << ", whose files are unchanged";
        }
        else if (backupIndex == lastWriteIndex_)
        {
            where << "was written at the last write time, " << runTime_.path()/tn;
        }
        else
        {
            backup_.clearHalos();
            writeState(backup_, backupTime_, tn, backupIndex, dt);
            where << "was written to " << runTime_.path()/tn;
        }
        FatalErrorInFunction
            << "Blow-up at step " << runTime_.timeIndex()
            << " (time " << runTime_.value() << "): particle "
            << ps_.id[bad] << " has rho = " << ps_.rho[bad] << ", U = ("
            << ps_.U[bad][0] << " " << ps_.U[bad][1] << "...), x = ("
            << ps_.x[bad][0] << " " << ps_.x[bad][1] << "...)" << nl
            << "    The last good state (time " << backupTime_
            << ") " << where.str().c_str() << nl
            << "    Reduce maxCo or check the speed of sound." << nl
            << exit(FatalError);
    }

    wallGuard();
    removeEscaped();

    // Warn when the Mach number passes 0.1, and again each time it grows by
    // a further 25 %
    const scalar Ma = maxSpeed()/eos_->c0();
    if (Ma > max(0.1, 1.25*machWarned_))
    {
        WarningInFunction
            << "Mach number " << Ma << " exceeds 0.1 at time "
            << runTime_.value() << ": the flow is no longer weakly"
            << " compressible; raise c0" << endl;
        machWarned_ = Ma;
    }
}


template<int D>
void Foam::SPH::sphSystemD<D>::writeParticles()
{
    if (runTime_.timeName() == startTimeName_)
    {
        // A time step too small for the time name's precision: the start
        // time's files are input and are not written over
        FatalIOErrorInFunction(runTime_.controlDict())
            << "The write at time " << runTime_.value() << " (step "
            << runTime_.timeIndex() << ") would go to the start time's"
            << " directory " << startTimeName_ << ": raise 'writePrecision'"
            << " or the time step" << exit(FatalIOError);
    }
    writeState
    (
        ps_,
        runTime_.value(),
        runTime_.timeName(),
        runTime_.timeIndex(),
        runTime_.deltaTValue()
    );
    lastWriteIndex_ = runTime_.timeIndex();
    Info<< "Wrote " << ps_.nOwned << " particles to "
        << runTime_.timeName() << endl;

    if (writeVTK_)
    {
        // Converted from the committed time directory, as sphToVTK does:
        // the same fields, and the values exactly as written
        vtkCloudWriter vtk(runTime_.path()/"VTK", cloudName_, vtkAscii_);
        vtk.readCloud(runTime_, runTime_.timeName());
        const fileName file
        (
            vtk.write
            (
                vtkCloudWriter::timeValue(runTime_.timeName()),
                runTime_.timeIndex()
            )
        );
        Info<< "Wrote " << file.relative(runTime_.path()) << endl;
    }
}


template<int D>
void Foam::SPH::sphSystemD<D>::report(const bool force)
{
    if (!force && step_ % logInterval_ != 0) return;

    const double now = clock_.elapsedTime();
    const double dtWall = std::max(now - lastReportWall_, 1e-9);
    const double rate = (particleSteps_ - lastReportParticleSteps_)/dtWall;
    lastReportWall_ = now;
    lastReportParticleSteps_ = particleSteps_;

    double rmin = GREAT, rmax = -GREAT;
    for (label i = 0; i < ps_.nOwned; ++i)
    {
        if (ps_.type[i] == fluidParticle)
        {
            rmin = std::min(rmin, ps_.rho[i]);
            rmax = std::max(rmax, ps_.rho[i]);
        }
    }
    const double umax = maxSpeed();
    const double t = runTime_.value();
    const double done = (t - startTime_)/max(runTime_.endTime().value() - startTime_, SMALL);
    const double eta = done > 0 ? (now - startWall_)*(1 - done)/done : 0;

    // The cores the run obtained over the interval: process CPU time over
    // wall time.  Well below the thread count, another process holds the
    // cores and every parallel loop waits for a descheduled thread
    const double cpu = processCpuTime();
    const double cores = (cpu - lastReportCpu_)/dtWall;
    lastReportCpu_ = cpu;
    const bool starved =
        nThreads_ > 1 && dtWall > 0.1 && cores < 0.75*nThreads_;
    bestRate_ = std::max(bestRate_, rate);

    Info<< "Time = " << runTime_.timeName()
        << "  deltaT = " << runTime_.deltaTValue()
        << "  step " << runTime_.timeIndex()
        << "  particles " << ps_.nOwned
        << "  max|U| = " << umax
        << "  Ma = " << umax/eos_->c0()
        << "  rho [" << rmin << ", " << rmax << "]"
        << "  " << rate << " particle-steps/s"
        << "  threads " << nThreads_ << " (" << cores << " cores)"
        << "  ETA " << eta << " s";
    if (walls_->guardCorrections())
    {
        Info<< "  wall guard " << walls_->guardCorrections();
    }
    Info<< endl;
    if (starved)
    {
        Info<< "    Starved: " << nThreads_ << " threads obtained " << cores
            << " cores since the last report (" << rate
            << " particle-steps/s, best so far " << bestRate_
            << "): another process competes for the cores; fewer threads"
            << " (OMP_NUM_THREADS) run faster on a busy machine" << endl;
    }

    if (force)
    {
        const scalar m = fluidMass();
        Info<< nl << "Summary: " << step_ << " steps, "
            << particleSteps_/std::max(now - startWall_, 1e-9)
            << " particle-steps/s on " << nThreads_ << " threads" << nl
            << "    fluid mass " << m << " (start " << startFluidMass_
            << ", relative change " << (m - startFluidMass_)/startFluidMass_
            << ")" << nl
            << "    particles removed (left the domain) " << nRemoved_ << nl
            << "    wall guard corrections " << walls_->guardCorrections()
            << " (fluid particles put back onto the wall surface)" << nl
            << "    largest Mach number warned about "
            << (machWarned_ > 0 ? Foam::name(machWarned_) : word("none"))
            << endl;
    }
}


// ************************************************************************* //
