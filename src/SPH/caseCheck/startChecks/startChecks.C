// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "startChecks.H"
#include "cloudIO.H"
#include "cellList.H"
#include "StringStream.H"
#include "PstreamReduceOps.H"
#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<int D>
Foam::SPH::startChecks<D>::startChecks
(
    const Time& runTime,
    sphSettings& settings,
    const IOdictionary& dict,
    const particleSet<D>& ps,
    periodicBox<D>& box,
    const Vec<D>& g
)
:
    runTime_(runTime),
    settings_(settings),
    dict_(dict),
    ps_(ps),
    box_(box),
    g_(g),
    dx_(settings.dx())
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<int D>
void Foam::SPH::startChecks<D>::checkValues() const
{
    const fileName dir
    (
        runTime_.path()/runTime_.timeName()/cloudIO::cloudDir(settings_.cloudName())
    );
    const label n = ps_.nOwned;
    // (a parallel run: over every rank)
    const label nf = returnReduce(ps_.nFluid(), sumOp<label>());

    if (nf == 0)
    {
        FatalErrorInFunction
            << "No fluid particles in " << dir << exit(FatalError);
    }

    const scalar rho0 = settings_.eos().rho0();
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
         && std::abs(ps_.rho[i]/rho0 - 1) > settings_.maxDensityVariation()
        )
        {
            FatalIOErrorInFunction(dict_)
                << "Fluid particle " << ps_.id[i] << " of " << dir/"rho"
                << " has rho = " << ps_.rho[i] << ", but entry 'rho0' of "
                << dict_.objectPath() << " is " << rho0 << ": |rho/rho0 - 1| = "
                << std::abs(ps_.rho[i]/rho0 - 1) << " exceeds"
                << " maxDensityVariation " << settings_.maxDensityVariation() << nl
                << "    (was rho0 changed after the set-up? Set the particles"
                << " up again, e.g. with sphSetParticles)"
                << exit(FatalIOError);
        }
    }
}


template<int D>
void Foam::SPH::startChecks<D>::checkDomain() const
{
    const fileName dir
    (
        runTime_.path()/runTime_.timeName()/cloudIO::cloudDir(settings_.cloudName())
    );
    const label n = ps_.nOwned;

    // Default domain: the particles' box grown by 25 % of its extent
    if (!settings_.userDomain())
    {
        for (int d = 0; d < D; ++d)
        {
            double lo = GREAT, hi = -GREAT;
            for (label i = 0; i < n; ++i)
            {
                lo = std::min(lo, ps_.x[i][d]);
                hi = std::max(hi, ps_.x[i][d]);
            }
            reduce(lo, minOp<double>());
            reduce(hi, maxOp<double>());
            const double ext = std::max(hi - lo, 10*dx_);
            box_.lo[d] = lo - 0.25*ext;
            box_.hi[d] = hi + 0.25*ext;
        }
    }
    Info<< "Domain "
        << (
               settings_.userDomain()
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
}


template<int D>
void Foam::SPH::startChecks<D>::checkSpacing() const
{
    const fileName dir
    (
        runTime_.path()/runTime_.timeName()/cloudIO::cloudDir(settings_.cloudName())
    );
    const label n = ps_.nOwned;
    const label nf = ps_.nFluid();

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
}


template<int D>
void Foam::SPH::startChecks<D>::checkWalls() const
{
    const fileName dir
    (
        runTime_.path()/runTime_.timeName()/cloudIO::cloudDir(settings_.cloudName())
    );
    const label n = ps_.nOwned;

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
}


template<int D>
void Foam::SPH::startChecks<D>::setSoundSpeed() const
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
        reduce(lo, minOp<double>());
        reduce(hi, maxOp<double>());
        // (the fastest particle: the rank that has it names it)
        const scalar U0here = U0;
        reduce(U0, maxOp<scalar>());
        if (U0here < U0) iFast = -1;
        if (gMag > 0) H = hi - lo + dx_;
    }

    // A given c0 too small for the fastest start velocity: name the
    // particle (the equation of state only knows the speed)
    const dictionary& eosDict = settings_.eos().dict();
    if
    (
        iFast >= 0
     && eosDict.found("c0") && !eosDict.found("Ma") && !eosDict.found("Uref")
     && U0 >= std::sqrt(2*gMag*H)
     && settings_.eos().c0() < 10*U0*(1 - 1e-12)
    )
    {
        FatalIOErrorInFunction(eosDict)
            << "Speed of sound c0 = " << settings_.eos().c0() << " m/s is too small for"
            << " the start velocity: fluid particle " << ps_.id[iFast]
            << " of " << runTime_.path()/runTime_.timeName()
              /cloudIO::cloudDir(settings_.cloudName())/"U"
            << " has |U| = " << U0 << " m/s (Mach " << U0/settings_.eos().c0()
            << "; the limit is 0.1): raise c0 to at least " << 10*U0
            << ", or check that velocity" << exit(FatalIOError);
    }

    settings_.eos().resolveSoundSpeed(gMag, H, U0);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<int D>
void Foam::SPH::startChecks<D>::run() const
{
    checkValues();
    checkDomain();
    checkSpacing();
    checkWalls();
    setSoundSpeed();
}


// * * * * * * * * * * * * * * Explicit Instantiation  * * * * * * * * * * //

template class Foam::SPH::startChecks<2>;
template class Foam::SPH::startChecks<3>;

// ************************************************************************* //
