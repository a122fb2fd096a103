// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "sphSettings.H"
#include "dictionaryCheck.H"
#include "threadPolicy.H"
#include "gatheredKernel.H"
#include "uniformDimensionedFields.H"
#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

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


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::SPH::sphSettings::checkEntries() const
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
            "minParticlesPerThread", "adaptThreads", "maxDensityVariation",
            "kernel", "fluid",
            "densityDiffusion", "walls", "timeScheme", "shifting",
            "kernelCorrection", "tensileInstabilityControl",
            "densityEquation", "pressureGradient", "pairPrecision",
            "gravityRampTime",
            "domain", "caseCheck", "movingWalls", "dampingZones",
            "openBoundaries"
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
}


void Foam::SPH::sphSettings::readScalars()
{
    const dictionary& dict = dict_;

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
    adaptThreads_ = dict.getOrDefault<bool>("adaptThreads", true);
    maxDensityVariation_ =
        dict.getOrDefault<scalar>("maxDensityVariation", 0.5);
    if (!(maxDensityVariation_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'maxDensityVariation' (the largest |rho/rho0 - 1|"
            << " before a step counts as a blow-up) must be positive, found "
            << maxDensityVariation_ << exit(FatalIOError);
    }

    gravityRampTime_ = dict.getOrDefault<scalar>("gravityRampTime", 0);
    if (gravityRampTime_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'gravityRampTime' must be >= 0, found "
            << gravityRampTime_ << exit(FatalIOError);
    }
}


void Foam::SPH::sphSettings::readModels()
{
    const dictionary& dict = dict_;

    // An absent kernel block: its defaults, named as the block would be
    dictionary emptyDict;
    emptyDict.name() = dict.name() + ".kernel";

    kernel_ = kernel::New
    (
        dict.found("kernel") ? dict.subDict("kernel") : emptyDict,
        dim_
    );
    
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

    summationDensity_ =
        dictionaryCheck::isAlternative
        (
            dict, "densityEquation", "continuity", "summation"
        );
    pressureDifference_ =
        dictionaryCheck::isAlternative
        (
            dict, "pressureGradient", "symmetric", "difference"
        );
    mixedPrecision_ =
        dictionaryCheck::isAlternative
        (
            dict, "pairPrecision", "double", "mixed"
        );
    if (mixedPrecision_ && !singleLanesBuilt())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'pairPrecision' is mixed, but this libSPH was built"
            << " without the single-precision pair lanes: rebuild with"
            << " SPH_MIXED_PRECISION=1 ./Allwmake, or set pairPrecision"
            << " double" << exit(FatalIOError);
    }
    if (summationDensity_ && diffusion_->type() != "none")
    {
        FatalIOErrorInFunction(dict)
            << "densityEquation summation sets the density from the kernel"
            << " sum every evaluation: a density diffusion ("
            << diffusion_->type() << ") has nothing to act on; set"
            << " densityDiffusion { type none; }" << exit(FatalIOError);
    }
    if (summationDensity_ && walls_->evolvesDensity())
    {
        FatalIOErrorInFunction(dict)
            << "densityEquation summation needs walls that set their own"
            << " density (adami), not " << walls_->type()
            << exit(FatalIOError);
    }
}


void Foam::SPH::sphSettings::readGravity()
{
    // Gravity, OpenFOAM's constant/g: required (a missing or unreadable
    // file must not turn gravity off); g (0 0 0) for a scene without it
    {
        // (the case's, also in a parallel run's processor directories)
        const fileName gFile(runTime_.globalPath()/runTime_.constant()/"g");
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
        g_ = g;
        if (dim_ == 2 && std::abs(g.z()) > 0)
        {
            FatalErrorInFunction
                << "A 2D case needs g in the x-y plane, found " << g
                << " in " << gField.objectPath() << exit(FatalError);
        }
    }
}


void Foam::SPH::sphSettings::readDomain()
{
    const dictionary& dict = dict_;

    // Domain and periodic directions
    periodic_ = false;
    domainMin_ = Zero;
    domainMax_ = Zero;
    if (dict.found("domain"))
    {
        const dictionary& dd = dict.subDict("domain");
        dictionaryCheck::allowOnly(dd, {"min", "max", "periodic"});
        const vector lo(dd.get<vector>("min"));
        const vector hi(dd.get<vector>("max"));
        domainMin_ = lo;
        domainMax_ = hi;
        for (int d = 0; d < dim_; ++d)
        {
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
            if (d < 0 || d >= dim_)
            {
                FatalIOErrorInFunction(dd)
                    << "Entry 'periodic': unknown direction " << w
                    << " (valid: x y" << (dim_ == 3 ? " z" : "") << ")"
                    << exit(FatalIOError);
            }
            periodic_[d] = true;
        }
        userDomain_ = true;
    }
}


void Foam::SPH::sphSettings::readControls()
{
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
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::sphSettings::sphSettings
(
    const Time& runTime,
    dictionary& dict,
    const label dim
)
:
    runTime_(runTime),
    dict_(dict),
    dim_(dim),
    dx_(0),
    logInterval_(100),
    minParticlesPerThread_(1000),
    adaptThreads_(true),
    maxDensityVariation_(0.5),
    kgcContinuity_(false),
    kgcMomentum_(false),
    tic_(false),
    summationDensity_(false),
    pressureDifference_(false),
    mixedPrecision_(false),
    g_(Zero),
    gravityRampTime_(0),
    userDomain_(false),
    domainMin_(Zero),
    domainMax_(Zero),
    periodic_(false),
    adjustTimeStep_(true),
    maxCo_(0.2),
    maxDeltaT_(GREAT),
    writeVTK_(false),
    vtkAscii_(false)
{
    checkEntries();

    // The optional entries left out are listed with their defaults
    // (OpenFOAM's writeOptionalEntries, for the reads below)
    Info<< "Defaults of the optional entries left out of " << dict.name()
        << ":" << endl;
    const int writeOptional = dictionary::writeOptionalEntries;
    dictionary::writeOptionalEntries = 1;

    readScalars();
    readModels();
    readGravity();
    readDomain();
    readControls();

    dictionary::writeOptionalEntries = writeOptional;
    InfoErr<< endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::IOobject Foam::SPH::sphSettings::propertiesIO
(
    const Time& runTime,
    const bool registerObject
)
{
    return IOobject
    (
        "sphProperties",
        runTime.constant(),
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        registerObject
    );
}


void Foam::SPH::sphSettings::describe
(
    const int nThreads,
    const int maxThreads
) const
{
    const scalar hh = h();
    Info<< "    kernel " << kernel_->type() << ", h = " << hh
        << " m (h/dx = " << kernel_->hdx() << "), support "
        << kernel_->support(hh) << " m" << nl
        << "    equation of state " << eos_->type() << ", rho0 = "
        << eos_->rho0() << ", c0 = " << eos_->c0() << nl
        << "    viscosity " << viscosity_->type()
        << ", density diffusion " << diffusion_->type()
        << ", walls " << walls_->type()
        << ", time scheme " << timeScheme_->type()
        << ", shifting " << shifting_->type()
        << ", kernel correction (continuity " << kgcContinuity_
        << ", momentum " << kgcMomentum_ << ")"
        << ", tensile instability control " << tic_
        << ", density " << (summationDensity_ ? "summation" : "continuity")
        << ", pressure gradient "
        << (pressureDifference_ ? "difference" : "symmetric")
        << ", pair precision " << (mixedPrecision_ ? "mixed" : "double")
        << nl
        << "    gravity (";
    for (label d = 0; d < dim_; ++d) Info<< (d ? " " : "") << g_[d];
    Info<< ")" << nl
        << "    threads " << nThreads << " of " << maxThreads;
    if (nThreads < maxThreads)
    {
        Info<< " (fewer than minParticlesPerThread "
            << minParticlesPerThread_ << " particles per thread)";
    }
    if (nThreads > 1)
    {
        Info<< nl << "    idle threads: " << threadPolicy::describe().c_str();
    }
    Info<< endl;
}


Foam::SPH::schemeModels Foam::SPH::sphSettings::models() const
{
    return schemeModels
    {
        eos_(), viscosity_(), diffusion_(), walls_(), shifting_(),
        kgcContinuity_, kgcMomentum_, tic_, summationDensity_,
        pressureDifference_
    };
}


Foam::vector Foam::SPH::sphSettings::gravityAt(const scalar t) const
{
    if (gravityRampTime_ > 0 && t < gravityRampTime_)
    {
        // Adami, Hu & Adams (2012): g(t) = g (sin((t/tr - 1/2) pi) + 1)/2
        const scalar f =
            0.5*(std::sin((t/gravityRampTime_ - 0.5)*M_PI) + 1);
        return f*g_;
    }
    return g_;
}


// ************************************************************************* //
