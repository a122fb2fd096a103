// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "sphCaseCheck.H"
#include "sphSettings.H"
#include "cloudIO.H"
#include "sphSystem.H"
#include "kernel.H"
#include "equationOfState.H"
#include "uniformDimensionedFields.H"
#include "OStringStream.H"
#include <cmath>
#include <limits>
#include <algorithm>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- Write t to os; strings without the quotes of an Ostream string token
template<class T>
inline void put(Ostream& os, const T& t)
{
    os << t;
}

inline void put(Ostream& os, const string& t)
{
    os << t.c_str();
}

inline void put(Ostream& os, const std::string& t)
{
    os << t.c_str();
}


//- Concatenate anything an Ostream writes into a string
template<class... Args>
string cat(const Args&... args)
{
    OStringStream os;
    os.precision(4);
    int dummy[] = {0, ((void)put(os, args), 0)...};
    (void)dummy;
    return os.str();
}


// Measured throughput, ns per fluid particle-step, and the cost of each
// switch against the reference configuration (Fourtakas diffusion,
// artificial viscosity, Adami walls, kick-drift-kick, Wendland C2), from
// doc/benchmark.md (2026-12-15): the 2D and 3D tables at about 80k fluid
// particles, and the table 'Cost of each switch' (80k, 2D, 1 thread).
const scalar ns2D1 = 253.1, ns2D2 = 137.2;
const scalar ns3D1 = 2384, ns3D2 = 1232;
const scalar nsReference = 292.9;
const scalar nsNoDiffusion = 267.2;
const scalar nsMolteni = 279.2;
const scalar nsAntuono = 467.9;
const scalar nsFade = 334.3;
const scalar nsLaminar = 273.0;
const scalar nsFickian = 345.8;
const scalar nsDeltaPlus = 399.4;
const scalar nsTIC = 394.8;
const scalar nsDeltaPlusTIC = 438.0;
const scalar nsKernelCorrection = 401.9;
const scalar nsDynamicWalls = 296.9;
const scalar nsPredictorCorrector = 576.2;

//- Percent of a switch against the reference
string percent(const scalar ns)
{
    const label p = label(std::lround(100*(ns/nsReference - 1)));
    return cat(p >= 0 ? "+" : "", p, " %");
}


} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::sphCaseCheck::sphCaseCheck(const Time& runTime)
:
    runTime_(runTime),
    instance_(runTime.timeName()),
    dim_(0),
    dx_(0),
    hdx_(0),
    h_(0),
    R_(0),
    rho0_(0),
    c0_(0),
    g_(Zero),
    nu_(0),
    surfaceFade_(false),
    tic_(false),
    kgc_(false),
    userDomain_(false),
    periodic_(false),
    startTime_(runTime.value()),
    endTime_(runTime.endTime().value()),
    maxCo_(0.2),
    maxDeltaT_(GREAT),
    adjustTimeStep_(true),
    deltaT_(runTime.deltaTValue()),
    nFluid_(0),
    nWall_(0),
    Uff_(0),
    Ufront_(0),
    Ujet_(0),
    U0_(0),
    Uwall_(0),
    Umax_(0),
    sReach_(0),
    layersNeeded_(0),
    dt_(0),
    nSteps_(0),
    ns1_(0),
    ns2_(0),
    switchFactor_(1)
{
    const IOdictionary dict(sphSettings::propertiesIO(runTime));
    readSettings(dict);
    readKernel(dict);

    const dictionary& fluid = dict.subDict("fluid");
    autoPtr<equationOfState> eos
    (
        equationOfState::New(fluid.subDict("equationOfState"))
    );
    rho0_ = eos->rho0();
    eosType_ = fluid.subDict("equationOfState").get<word>("type");

    // Particles of the current time
    vectorField x;
    labelField type;
    vectorField U;
    readParticles(dict, x, type, U);
    if (nFluid_ == 0)
    {
        FatalErrorInFunction
            << "No fluid particles in " << cloudDir_ << exit(FatalError);
    }
    if (!userDomain_)
    {
        defaultDomain(x);
    }

    analyse(x, type);
    speeds(U, type);
    soundSpeed(*eos);

    checkMach(eos->Ma() > 0);
    checkWallLayers();
    checkDomain();
    runTimeEstimate();
    switches();
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::SPH::sphCaseCheck::add
(
    const word& topic,
    const bool warning,
    const string& text
)
{
    findings_.append(finding{topic, warning, text});
}


void Foam::SPH::sphCaseCheck::readSettings(const IOdictionary& dict)
{
    dim_ = dict.get<label>("dimension");
    if (dim_ != 2 && dim_ != 3)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'dimension' must be 2 or 3, found " << dim_
            << exit(FatalIOError);
    }
    dx_ = dict.get<scalar>("dx");
    if (!(dx_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'dx' (particle spacing) must be positive, found "
            << dx_ << exit(FatalIOError);
    }

    const dictionary emptyDict;
    auto sub = [&](const word& name) -> const dictionary&
    {
        return dict.found(name) ? dict.subDict(name) : emptyDict;
    };

    kernelType_ = sub("kernel").getOrDefault<word>("type", "wendlandC2");

    const dictionary& fluid = dict.subDict("fluid");
    const dictionary& visc = fluid.subDict("viscosity");
    viscosityType_ = visc.get<word>("type");
    nu_ = visc.getOrDefault<scalar>("nu", 0);

    diffusionType_ = sub("densityDiffusion").getOrDefault<word>("type", "none");
    surfaceFade_ = sub("densityDiffusion").found("surfaceFade");
    wallType_ = sub("walls").getOrDefault<word>("type", "adami");
    wallSlip_ = sub("walls").getOrDefault<word>("slip", "noSlip");
    timeScheme_ =
        sub("timeScheme").getOrDefault<word>("type", "kickDriftKick");
    shiftingType_ = sub("shifting").getOrDefault<word>("type", "none");
    tic_ = dict.getOrDefault<bool>("tensileInstabilityControl", false);
    kgc_ =
        sub("kernelCorrection").getOrDefault<bool>("continuity", false)
     || sub("kernelCorrection").getOrDefault<bool>("momentum", false);

    // Gravity: constant/g, as sphFoam reads it (none: g = 0)
    {
        IOobject gIO
        (
            "g",
            runTime_.constant(),
            runTime_,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        );
        if (gIO.typeHeaderOk<uniformDimensionedVectorField>(true))
        {
            gIO.readOpt() = IOobject::MUST_READ;
            g_ = uniformDimensionedVectorField(gIO).value();
        }
        if (dim_ == 2) g_.z() = 0;
    }

    if (dict.found("domain"))
    {
        const dictionary& dd = dict.subDict("domain");
        domain_ = boundBox(dd.get<vector>("min"), dd.get<vector>("max"));
        for (const word& w : dd.getOrDefault<wordList>("periodic", wordList()))
        {
            if (w == "x") periodic_[0] = true;
            if (w == "y") periodic_[1] = true;
            if (w == "z") periodic_[2] = true;
        }
        userDomain_ = true;
    }

    const dictionary& cd = runTime_.controlDict();
    adjustTimeStep_ = cd.getOrDefault<bool>("adjustTimeStep", true);
    maxCo_ = cd.getOrDefault<scalar>("maxCo", 0.2);
    maxDeltaT_ = cd.getOrDefault<scalar>("maxDeltaT", GREAT);
}


void Foam::SPH::sphCaseCheck::readKernel(const dictionary& dict)
{
    // The model's kernel, as sphFoam selects it
    const dictionary emptyDict;
    const autoPtr<kernel> K
    (
        kernel::New
        (
            dict.found("kernel") ? dict.subDict("kernel") : emptyDict,
            dim_
        )
    );
    hdx_ = K->hdx();
    h_ = hdx_*dx_;
    R_ = K->support(h_);
}


void Foam::SPH::sphCaseCheck::readParticles
(
    const dictionary& dict,
    vectorField& x,
    labelField& type,
    vectorField& U
)
{
    const word cloudName(dict.getOrDefault<word>("cloudName", "particles"));
    cloudDir_ = runTime_.path()/instance_/cloudIO::cloudDir(cloudName);
    x = cloudIO::readPositions(cloudDir_/"positions");
    const label n = x.size();
    type = labelField(n, 0);
    cloudIO::readField(runTime_, instance_, cloudName, "type", type, n, false);
    U = vectorField(n, Zero);
    cloudIO::readField(runTime_, instance_, cloudName, "U", U, n, false);
    forAll(type, i)
    {
        bool finite = true;
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            finite = finite && std::isfinite(x[i][d]) && std::isfinite(U[i][d]);
        }
        // The solver may call the check before its own checks of the
        // particles: what the analysis cannot use is refused here
        if (!finite || (type[i] != 0 && type[i] != 1))
        {
            FatalErrorInFunction
                << "Particle " << i << " of " << cloudDir_ << " has x = "
                << x[i] << ", U = " << U[i] << ", type " << type[i]
                << exit(FatalError);
        }
        if (type[i] == 0) ++nFluid_;
        else ++nWall_;
    }
}


void Foam::SPH::sphCaseCheck::defaultDomain(const vectorField& x)
{
    // sphFoam's default: the particles' box grown by 25 % of its extent
    point lo(point::uniform(GREAT)), hi(point::uniform(-GREAT));
    for (const point& p : x)
    {
        lo = min(lo, p);
        hi = max(hi, p);
    }
    for (direction d = 0; d < 3; ++d)
    {
        const scalar ext = std::max(hi[d] - lo[d], 10*dx_);
        lo[d] -= 0.25*ext;
        hi[d] += 0.25*ext;
    }
    domain_ = boundBox(lo, hi);
}


void Foam::SPH::sphCaseCheck::speeds
(
    const vectorField& U,
    const labelField& type
)
{
    forAll(U, i)
    {
        if (type[i] == 0) U0_ = std::max(U0_, mag(U[i]));
        else Uwall_ = std::max(Uwall_, mag(U[i]));
    }

    const scalar g = mag(g_);
    Umax_ = U0_;
    UmaxFrom_ = "initial speed";
    if (Uwall_ > Umax_)
    {
        Umax_ = Uwall_;
        UmaxFrom_ = "moving wall";
    }
    if (scene_.gravity)
    {
        const scalar dH = std::max(scene_.sTop - scene_.sLow, scalar(0));
        Uff_ = std::sqrt(U0_*U0_ + 2*g*dH);
        if (Uff_ > Umax_)
        {
            Umax_ = Uff_;
            UmaxFrom_ = "free-fall";
        }
        if (scene_.spreads)
        {
            Ufront_ = 2*std::sqrt(g*scene_.H);
            // The jet thrown up where the front hits a wall: the front's
            // head Uf^2/(2 g) = 2H and the impulse of the impact give a
            // run-up head of 3H, Uj = sqrt(Uf^2 + 2 g 3H) = sqrt(10 g H)
            // (damBreak2D: 3.35 m/s against 3.31 m/s reached by the jet
            // at the wall's foot; damBreakLobovsky 5.42 against 4.9)
            Ujet_ = std::sqrt(Ufront_*Ufront_ + 2*g*3*scene_.H);
            if (Ufront_ > Umax_)
            {
                Umax_ = Ufront_;
                UmaxFrom_ = "dam-break front";
            }
            if (Ujet_ > Umax_)
            {
                Umax_ = Ujet_;
                UmaxFrom_ = "impact-jet";
            }
        }
        // Ballistic reach: the largest speed thrown up from the floor of a
        // flow that spreads; the initial speeds from the fluid's top
        const scalar Ui = std::max(U0_, Uwall_);
        sReach_ = scene_.sTop + Ui*Ui/(2*g);
        if (scene_.spreads)
        {
            sReach_ = std::max(sReach_, scene_.sLow + Umax_*Umax_/(2*g));
        }
    }
}


void Foam::SPH::sphCaseCheck::soundSpeed(equationOfState& eos)
{
    // Given, or derived by the equation of state from Ma with the fluid
    // height and initial speed that sphFoam passes it
    if (eos.Ma() > 0)
    {
        const scalar Hf = scene_.gravity ? scene_.H : 0;
        eos.resolveSoundSpeed(mag(g_), Hf, U0_);
        c0_ = eos.c0();
        const dictionary& ed = eos.dict();
        c0Source_ = cat
        (
            "derived by the equation of state from Ma = ", eos.Ma(),
            ": c0 = max(Uref, sqrt(dpMax/rho0))/Ma with Uref = ",
            ed.found("Uref")
          ? cat(ed.get<scalar>("Uref"), " m/s (given)")
          : cat
            (
                "max(sqrt(2 g H), U0) = ",
                std::max(std::sqrt(2*mag(g_)*Hf), U0_), " m/s (H = ", Hf,
                " m)"
            ),
            ", dpMax = ", ed.getOrDefault<scalar>("dpMax", rho0_*mag(g_)*Hf),
            " Pa"
        );
    }
    else
    {
        c0_ = eos.c0();
        c0Source_ = "given: fluid/equationOfState/c0";
    }
}


void Foam::SPH::sphCaseCheck::runTimeEstimate()
{
    const scalar g = mag(g_);
    if (adjustTimeStep_)
    {
        dt_ = maxCo_*h_/(c0_ + Umax_);
        if (g > 0) dt_ = std::min(dt_, 0.25*std::sqrt(h_/g));
        if ((viscosityType_ == "laminar" || viscosityType_ == "monaghanCleary") && nu_ > 0)
        {
            dt_ = std::min(dt_, 0.125*h_*h_/nu_);
        }
        dt_ = std::min(dt_, maxDeltaT_);
    }
    else
    {
        dt_ = deltaT_;
    }
    nSteps_ = std::max(endTime_ - startTime_, scalar(0))/dt_;

    // Cost of the switches in use against the reference configuration
    OStringStream os;
    auto use = [&](const char* name, const scalar ns)
    {
        switchFactor_ *= ns/nsReference;
        os << (os.str().empty() ? "" : ", ") << name << " "
           << percent(ns).c_str();
    };
    if (diffusionType_ == "none") use("no density diffusion", nsNoDiffusion);
    if (diffusionType_ == "molteniColagrossi") use("molteniColagrossi", nsMolteni);
    if (diffusionType_ == "antuono") use("antuono", nsAntuono);
    if (surfaceFade_ && shiftingType_ == "none") use("surfaceFade", nsFade);
    if ((viscosityType_ == "laminar" || viscosityType_ == "monaghanCleary")) use("laminar viscosity", nsLaminar);
    if (shiftingType_ == "fickian") use("fickian shifting", nsFickian);
    if (shiftingType_ == "deltaPlus" && tic_)
    {
        use("deltaPlus + TIC", nsDeltaPlusTIC);
    }
    else
    {
        if (shiftingType_ == "deltaPlus") use("deltaPlus shifting", nsDeltaPlus);
        if (tic_) use("TIC", nsTIC);
    }
    if (kgc_) use("kernel correction", nsKernelCorrection);
    if (wallType_ == "dynamic") use("dynamic walls", nsDynamicWalls);
    if (timeScheme_ == "predictorCorrector")
    {
        use("predictorCorrector", nsPredictorCorrector);
    }
    switchCosts_ = os.str();

    ns1_ = (dim_ == 2 ? ns2D1 : ns3D1)*switchFactor_;
    ns2_ = (dim_ == 2 ? ns2D2 : ns3D2)*switchFactor_;
}


void Foam::SPH::sphCaseCheck::checkMach(const bool c0FromMa)
{
    const scalar Ma = Umax_/c0_;
    // 10 Umax plus a margin of 10 %: the estimates are not bounds
    const scalar c0r = std::ceil(11*Umax_ - 1e-9);
    if (Ma > 0.1*(1 + 1e-9))
    {
        add
        (
            "Mach", true,
            cat
            (
                "Mach number ", Ma, " = ", Umax_, "/", c0_,
                " exceeds 0.1 (", UmaxFrom_, " estimate): raise c0 to"
                " 10 Umax + 10 % = ", c0r, " m/s",
                c0FromMa
              ? cat
                (
                    " (e.g. 'Uref ", std::ceil(110*Umax_)/100,
                    ";' in fluid/equationOfState)"
                )
              : string(" (fluid/equationOfState/c0)")
            )
        );
    }
    else if (Umax_ > 0 && c0_ > 15*Umax_)
    {
        add
        (
            "Mach", false,
            cat
            (
                "c0 = ", c0_, " m/s is ", c0_/Umax_, " x Umax: c0 = ",
                c0r, " m/s (10 Umax + 10 %) keeps Ma <= 0.1 with about ",
                std::lround(100*(1 - (c0r + Umax_)/(c0_ + Umax_))),
                " % fewer steps"
            )
        );
    }
}


void Foam::SPH::sphCaseCheck::checkWallLayers()
{
    if (nWall_ && scene_.nWet && scene_.nThin)
    {
        add
        (
            "walls", true,
            cat
            (
                scene_.nThin, " of ", scene_.nWet, " wall surface"
                " particles the fluid can reach have fewer than ",
                layersNeeded_,
                " layers behind them (fewest ", scene_.layersMin,
                " at ", scene_.thinAt, "): the kernel support R = ",
                R_/dx_, " dx = ", R_, " m reaches past the wall; give"
                " the walls ", layersNeeded_, " layers (",
                layersNeeded_*dx_, " m)"
            )
        );
    }
}


void Foam::SPH::sphCaseCheck::checkDomain()
{
    if (scene_.gravity)
    {
        if (!scene_.enclosed && scene_.sTop > scene_.sRim - 0.5*dx_)
        {
            add
            (
                "domain", true,
                cat
                (
                    "the fluid's top s = ", scene_.sTop, " m lies above the"
                    " rim of its container s = ", scene_.sRim, " m (at ",
                    scene_.rimAt, "): the walls are lower than the fluid"
                    " column, the fluid spills out and leaves the domain"
                    " (removed: the fluid mass is not kept)"
                )
            );
        }
        else if (!scene_.enclosed && sReach_ > scene_.sRim)
        {
            add
            (
                "domain", true,
                cat
                (
                    "splash height estimate s = ", sReach_, " m (s_low + "
                    "Umax^2/(2 g)) exceeds the rim of the container s = ",
                    scene_.sRim, " m (at ", scene_.rimAt, "): particles"
                    " can fly over the walls and leave the domain (removed:"
                    " the fluid mass is not kept); raise the walls by ",
                    sReach_ - scene_.sRim, " m (and the domain with"
                    " them) or close the container with a lid"
                )
            );
        }
    }
    else if
    (
        !scene_.enclosed
     && Umax_*(endTime_ - startTime_) > scene_.openDistance
    )
    {
        add
        (
            "domain", true,
            cat
            (
                "the fluid is not enclosed and moves up to Umax (endTime -"
                " startTime) = ", Umax_*(endTime_ - startTime_), " m, more"
                " than its distance ", scene_.openDistance, " m to an open"
                " face of the domain: particles can leave it (removed)"
            )
        );
    }
}


void Foam::SPH::sphCaseCheck::switches()
{
    const bool moving = U0_ > 0 || Uwall_ > 0;
    switchesDiffusion(moving);
    switchesNegativePressure(moving);
    switchesWalls();
    switchesCostly();
}


void Foam::SPH::sphCaseCheck::switchesDiffusion(const bool moving)
{
    const bool gravity = scene_.gravity;
    const bool fs = scene_.freeSurface;
    const bool atRest = gravity && !scene_.spreads && !moving;
    const bool walls = nWall_ > 0;
    const scalar Tstar =
        gravity && scene_.H > 0
      ? (endTime_ - startTime_)*std::sqrt(mag(g_)/scene_.H)
      : 0;

    if (gravity && fs && scene_.spreads && walls)
    {
        if (diffusionType_ == "none" || diffusionType_ == "molteniColagrossi")
        {
            add
            (
                "switches", false,
                cat
                (
                    "a free surface with gravity and wall impacts: use"
                    " 'densityDiffusion { type fourtakas; delta 0.1; }'"
                    " (wall-pressure noise 1.18 -> 0.142 rho g H in the"
                    " dam break; ", percent(nsReference), " against ",
                    percent(diffusionType_ == "none" ? nsNoDiffusion : nsMolteni),
                    " now, doc/switches.md)"
                )
            );
        }
        else if (diffusionType_ == "antuono")
        {
            add
            (
                "switches", false,
                cat
                (
                    "densityDiffusion antuono: fourtakas gives the same"
                    " wall-pressure noise (0.142 against 0.141 rho g H) at ",
                    nsReference, " instead of ", nsAntuono, " ns per"
                    " particle-step (", std::lround(100*(1 - nsReference/nsAntuono)),
                    " % less; no second neighbour pass; doc/switches.md)"
                )
            );
        }
    }
    if (atRest && fs)
    {
        if (Tstar > 40 && !surfaceFade_)
        {
            add
            (
                "switches", false,
                cat
                (
                    "a long run at rest (T sqrt(g/H) = ", Tstar, "): use"
                    " 'densityDiffusion { type fourtakas; surfaceFade (0.95"
                    " 0.99); }' (pressure error 0.31 % of rho0 g H at T ="
                    " 100, kinetic energy decays; ", percent(nsFade),
                    " without shifting; doc/switches.md)"
                )
            );
        }
        else if (diffusionType_ == "molteniColagrossi" && Tstar > 40)
        {
            add
            (
                "switches", false,
                "molteniColagrossi drifts at rest (pressure error 32 % of"
                " rho0 g H at T = 100): use fourtakas with surfaceFade"
            );
        }
    }
    if (surfaceFade_ && !(atRest && Tstar > 40))
    {
        add
        (
            "switches", false,
            cat
            (
                "surfaceFade is for long runs at rest (here ",
                atRest ? cat("at rest, T sqrt(g/H) = ", Tstar) : string("the fluid moves"),
                "): it changes little elsewhere (dam-break wall-pressure"
                " noise -10 %) and costs ", percent(nsFade),
                " without shifting: switch it off"
            )
        );
    }
}


void Foam::SPH::sphCaseCheck::switchesNegativePressure(const bool moving)
{
    const bool gravity = scene_.gravity;
    const bool fs = scene_.freeSurface;
    const bool internalVortical = !gravity && !fs && moving;
    const bool surfaceTension = !gravity && fs && moving;
    if (internalVortical)
    {
        if (shiftingType_ == "none")
        {
            add
            (
                "switches", false,
                cat
                (
                    "an internal flow without gravity: negative pressures"
                    " expected; use 'shifting { type fickian; }' and a"
                    " backgroundPressure (Taylor-Green: amplitude 0.21 ->"
                    " 1.0014 of exact; ", percent(nsFickian), "; doc/switches.md)"
                )
            );
        }
    }
    if (surfaceTension)
    {
        if (!tic_ || shiftingType_ != "deltaPlus")
        {
            add
            (
                "switches", false,
                cat
                (
                    "a free surface in motion without gravity (under"
                    " tension): negative pressures expected; use"
                    " 'tensileInstabilityControl yes;' and 'shifting { type"
                    " deltaPlus; R 0.4; }' (rotating patch: no clumping to"
                    " t = 5; ", percent(nsDeltaPlusTIC), " together;"
                    " doc/switches.md)"
                )
            );
        }
    }
    if (tic_ && !surfaceTension)
    {
        add
        (
            "switches", false,
            cat
            (
                "tensileInstabilityControl: the scene has no free surface"
                " under tension (", gravity ? "gravity holds it" : "no free surface",
                "); it costs ", percent(nsTIC), ": switch it off"
            )
        );
    }
    if (shiftingType_ != "none" && !internalVortical && !surfaceTension)
    {
        add
        (
            "switches", false,
            cat
            (
                "shifting ", shiftingType_, ": doc/switches.md needs it for"
                " internal flows with negative pressure and free surfaces"
                " under tension, not for this scene (",
                gravity ? "free surface under gravity" : "fluid at rest",
                "); it costs ",
                percent(shiftingType_ == "fickian" ? nsFickian : nsDeltaPlus),
                ": switch it off unless you need it"
            )
        );
    }
}


void Foam::SPH::sphCaseCheck::switchesWalls()
{
    const bool walls = nWall_ > 0;
    if ((viscosityType_ == "laminar" || viscosityType_ == "monaghanCleary") && walls && wallSlip_ != "noSlip")
    {
        add
        (
            "switches", false,
            "laminar viscosity with free-slip walls: the walls exert no"
            " shear; use 'walls { slip noSlip; }' for viscous walls"
            " (no extra cost)"
        );
    }
    if (wallType_ == "dynamic" && walls)
    {
        add
        (
            "switches", false,
            cat
            (
                "dynamic walls (", percent(nsDynamicWalls), "): Adami walls"
                " give the wall pressure of the fluid and carry the wall"
                " guard; doc/switches.md uses them for wall impacts"
            )
        );
    }
}


void Foam::SPH::sphCaseCheck::switchesCostly()
{
    // Costly switches the scene does not ask for
    if (kgc_)
    {
        add
        (
            "switches", false,
            cat
            (
                "kernelCorrection ", percent(nsKernelCorrection), ": needed"
                " only for first-order gradients near walls and in stretched"
                " distributions; switch it off otherwise"
            )
        );
    }
    if (timeScheme_ == "predictorCorrector")
    {
        add
        (
            "switches", false,
            cat
            (
                "predictorCorrector ", percent(nsPredictorCorrector),
                " per step (two evaluations): kickDriftKick unless the run"
                " is stiff or viscous-dominated"
            )
        );
    }
}


void Foam::SPH::sphCaseCheck::writeCase(Ostream& os) const
{
    const scalar g = mag(g_);

    os  << nl << "Case check (sphCaseCheck): particles of time " << instance_
        << " in " << cloudDir_.relative(runTime_.path()) << nl
        << "    " << dim_ << "D, dx = " << dx_ << " m, " << nFluid_
        << " fluid + " << nWall_ << " wall particles; kernel " << kernelType_
        << ", h = " << hdx_ << " dx, support R = " << R_/dx_ << " dx = "
        << R_ << " m" << nl;
    if (scene_.gravity)
    {
        os  << "    gravity " << g << " m/s^2; heights s along -g" << nl;
    }
    else
    {
        os  << "    no gravity" << nl;
    }
}


void Foam::SPH::sphCaseCheck::writeScene(Ostream& os) const
{
    os  << nl << "Scene (voxels of " << scene_.cell << " m, "
        << scene_.nCells << " cells)" << nl;
    if (scene_.gravity)
    {
        os  << "    fluid from s = " << scene_.sBottom << " to "
            << scene_.sTop << " m, depth H = " << scene_.H << " m; lowest"
            << " point the fluid can reach s_low = " << scene_.sLow << " m"
            << nl;
    }
    if (scene_.enclosed)
    {
        os  << "    container: closed (no path from the fluid to an open"
            << " face of the domain)" << nl;
    }
    else if (scene_.gravity)
    {
        os  << "    container: rim (lowest way out) at s = " << scene_.sRim
            << " m, at " << scene_.rimAt << nl;
    }
    else
    {
        os  << "    container: open (the fluid can reach a face of the"
            << " domain " << scene_.openDistance << " m away)" << nl;
    }
    os  << "    free surface: "
        << (scene_.freeSurface ? "yes (the fluid can reach empty space)"
                               : "no (the fluid fills its container)")
        << nl;
    if (scene_.gravity)
    {
        os  << "    the fluid "
            << (scene_.spreads
              ? "spreads (empty space below its top: a dam break)"
              : "is at rest in its container (no empty space below its top)")
            << nl;
    }
}


void Foam::SPH::sphCaseCheck::writeSpeeds(Ostream& os) const
{
    os  << nl << "Largest speed" << nl;
    if (scene_.gravity)
    {
        os  << "    free fall sqrt(U0^2 + 2 g dH), dH = s_top - s_low = "
            << scene_.sTop - scene_.sLow << " m: " << Uff_ << " m/s" << nl;
        if (scene_.spreads)
        {
            os  << "    dam-break front 2 sqrt(g H) (Ritter 1892): "
                << Ufront_ << " m/s" << nl
                << "    impact jet sqrt(Uf^2 + 2 g 3H) = sqrt(10 g H): "
                << Ujet_ << " m/s" << nl;
        }
    }
    os  << "    initial largest particle speed: " << U0_ << " m/s" << nl
        << "    moving walls (largest wall particle speed): " << Uwall_
        << " m/s" << nl
        << "    inflow: none (libSPH has no inflow boundary)" << nl
        << "    estimate Umax = " << Umax_ << " m/s (" << UmaxFrom_ << ")"
        << nl
        << "    c0 = " << c0_ << " m/s (" << c0Source_.c_str() << ")" << nl
        << "    Mach number Umax/c0 = " << Umax_/c0_ << " (limit 0.1: c0 >="
        << " 10 Umax = " << 10*Umax_ << " m/s; recommended c0 = 10 Umax +"
        << " 10 % = " << recommendedC0() << " m/s)" << nl;
}


void Foam::SPH::sphCaseCheck::writeWallLayers(Ostream& os) const
{
    os  << nl << "Wall layers" << nl;
    if (!nWall_)
    {
        os  << "    no wall particles" << nl;
    }
    else
    {
        os  << "    the support R = " << R_/dx_ << " dx needs "
            << layersNeeded_ << " layers behind the wall surface" << nl
            << "    wall surface particles the fluid can reach (per open"
            << " side) " << scene_.nWet;
        if (scene_.nWet)
        {
            os  << ", fewest layers behind one " << scene_.layersMin
                << " (at " << scene_.thinAt << "), " << scene_.nThin
                << " with fewer than " << layersNeeded_;
        }
        os  << nl;
    }
}


void Foam::SPH::sphCaseCheck::writeDomain(Ostream& os) const
{
    os  << nl << "Leaving the domain" << nl
        << "    domain " << domain_.min() << " " << domain_.max()
        << (userDomain_ ? " (constant/sphProperties)"
                        : " (the particles' box + 25 %)") << nl;
    if (scene_.gravity)
    {
        os  << "    splash height estimate "
            << (scene_.spreads ? "s_low + Umax^2/(2 g)" : "s_top + U0^2/(2 g)")
            << " = " << sReach_ << " m; rim ";
        if (scene_.enclosed) os << "none (closed)";
        else os << "s = " << scene_.sRim << " m";
        os  << nl;
    }
}


void Foam::SPH::sphCaseCheck::writeRunTime(Ostream& os) const
{
    os  << nl << "Expected run time" << nl
        << "    " << nFluid_ << " fluid particles x " << label(nSteps_ + 0.5)
        << " steps (dt = "
        << (adjustTimeStep_ ? "maxCo h/(c0 + Umax) = " : "deltaT = ")
        << dt_ << " s from " << startTime_ << " to " << endTime_ << " s)"
        << nl
        << "    x " << ns1_ << " ns per particle-step on 1 thread, " << ns2_
        << " on 2 (doc/benchmark.md, " << dim_ << "D at 80k: "
        << (dim_ == 2 ? ns2D1 : ns3D1) << " / "
        << (dim_ == 2 ? ns2D2 : ns3D2) << " ns";
    if (!switchCosts_.empty())
    {
        os  << "; switches: " << switchCosts_.c_str();
    }
    os  << ")" << nl
        << "    = " << nFluid_*nSteps_*ns1_*1e-9 << " s on 1 thread, "
        << nFluid_*nSteps_*ns2_*1e-9 << " s on 2 threads" << nl;
    if (nFluid_ < 20000)
    {
        // Measured 2026-12-17 on the project's 2-core machine (shared):
        // tutorials/damBreak2D before its c0 and walls were changed,
        // ExecutionTime 59.8 s for 9,012 steps of 3,200 fluid particles
        os  << "    (a scene this small runs slower per particle-step than"
            << " the benchmark's 80k: fixed costs per step, walls, function"
            << " objects; damBreak2D, 3,200 fluid + 1,952 wall particles,"
            << " measured 2,070 ns on 1 thread, 5 x the estimate)" << nl;
    }
}


void Foam::SPH::sphCaseCheck::writeVerdict(Ostream& os) const
{
    const label nw = nWarnings();
    os  << nl << "Verdict: " << nw << " WARNING" << (nw == 1 ? "" : "s")
        << nl;
    for (const finding& f : findings_)
    {
        if (f.warning)
        {
            os  << "WARNING (" << f.topic << "): " << f.text.c_str() << nl;
        }
    }
    for (const finding& f : findings_)
    {
        if (!f.warning)
        {
            os  << "    recommend (" << f.topic << "): " << f.text.c_str()
                << nl;
        }
    }
    if (findings_.empty())
    {
        os  << "    nothing to change" << nl;
    }
    os  << "Summary: Umax " << Umax_ << " m/s, c0 " << c0_ << " m/s, Ma "
        << Umax_/c0_ << ", wall layers "
        << (scene_.nWet ? scene_.layersMin : 0) << " (need " << layersNeeded_
        << "), rim " << (scene_.enclosed ? GREAT : scene_.sRim)
        << " m, splash " << sReach_ << " m, run time "
        << nFluid_*nSteps_*ns1_*1e-9 << " s (1 thread), " << nw
        << " warnings" << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::SPH::sphCaseCheck::nWarnings() const
{
    label n = 0;
    for (const finding& f : findings_) n += f.warning;
    return n;
}


void Foam::SPH::sphCaseCheck::write(Ostream& os) const
{
    const label p0 = os.precision();
    os.precision(4);

    writeCase(os);
    writeScene(os);
    writeSpeeds(os);
    writeWallLayers(os);
    writeDomain(os);
    writeRunTime(os);
    writeVerdict(os);

    os.precision(p0);
}


Foam::label Foam::SPH::sphCaseCheck::report(const Time& runTime)
{
    if (Pstream::parRun())
    {
        // Each rank holds a part of the particles: the report would be the
        // master's part
        Info<< "Case check: not run in parallel (sphCheckCase checks the"
            << " case before sphDecompose)" << nl << endl;
        return 0;
    }
    const bool throwing = FatalError.throwExceptions(true);
    const bool ioThrowing = FatalIOError.throwExceptions(true);
    label nWarnings = 0;
    try
    {
        const IOdictionary dict(sphSettings::propertiesIO(runTime));
        if (dict.getOrDefault<bool>("caseCheck", true))
        {
            const sphCaseCheck check(runTime);
            check.write(Info);
            nWarnings = check.nWarnings();
        }
    }
    catch (const Foam::error&)
    {
        // The solver reads the same input next and stops with its own
        // message; the check's is not repeated
        Info<< "Case check: not run (the input is checked next)" << nl
            << endl;
    }
    FatalError.throwExceptions(throwing);
    FatalIOError.throwExceptions(ioThrowing);
    return nWarnings;
}


// ************************************************************************* //
