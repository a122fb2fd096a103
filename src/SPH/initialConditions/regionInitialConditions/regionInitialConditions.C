// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "regionInitialConditions.H"
#include "setupChecks.H"
#include "mathematicalConstants.H"
#include <cmath>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::SPH::regionInitialConditions::readVelocity(const dictionary& vd)
{
    const word vt(vd.get<word>("type"));
    const string what("the velocity of region " + name_);
    if (vt == "uniform")
    {
        setupChecks::checkEntries(vd, {"type", "U"}, what);
        velocity_ = velocityModel::uniform;
        U_ = vd.get<vector>("U");
    }
    else if (vt == "rotation")
    {
        setupChecks::checkEntries(vd, {"type", "omega", "centre", "U"}, what);
        velocity_ = velocityModel::rotation;
        omega_ = vd.get<scalar>("omega");
        centre_ = vd.get<point>("centre");
        U_ = vd.getOrDefault<vector>("U", Zero);
    }
    else if (vt == "taylorGreen")
    {
        setupChecks::checkEntries(vd, {"type", "U", "L"}, what);
        velocity_ = velocityModel::taylorGreen;
        Utg_ = vd.get<scalar>("U");
        L_ = vd.get<scalar>("L");
        if (!(L_ > 0))
        {
            FatalIOErrorInFunction(vd)
                << "Entry 'L' of " << what.c_str() << " must be positive"
                << exit(FatalIOError);
        }
    }
    else if (vt == "expression")
    {
        setupChecks::checkEntries(vd, {"type", "U"}, what);
        velocity_ = velocityModel::expression;
        Uexpr_.reset(new positionExpression(vd, "U", true, what));
    }
    else
    {
        FatalIOErrorInFunction(vd)
            << "Unknown velocity type " << vt << " of region " << name_
            << " (valid: uniform rotation taylorGreen expression)"
            << exit(FatalIOError);
    }
}


void Foam::SPH::regionInitialConditions::readPressure(const dictionary& pd)
{
    const string what("the pressure of region " + name_);
    if (!fluid_)
    {
        FatalIOErrorInFunction(pd)
            << "Entry 'pressure' of wall region " << name_ << " in "
            << dict_.name() << ": only a fluid region takes a pressure (the"
            << " walls' pressure follows from the fluid's)"
            << exit(FatalIOError);
    }
    const word pt(pd.get<word>("type"));
    if (pt == "rotatingSquarePatch")
    {
        setupChecks::checkEntries
        (
            pd, {"type", "L", "omega", "centre", "terms"}, what
        );
        pressure_ = pressureModel::rotatingSquarePatch;
        patchL_ = pd.get<scalar>("L");
        if (!(patchL_ > 0))
        {
            FatalIOErrorInFunction(pd)
                << "Entry 'L' of " << what.c_str() << " must be positive"
                << exit(FatalIOError);
        }
        patchOmega_ = pd.get<scalar>("omega");
        patchCentre_ = pd.getOrDefault<point>("centre", Zero);
        patchTerms_ = pd.getOrDefault<label>("terms", 100);
    }
    else if (pt == "expression")
    {
        setupChecks::checkEntries(pd, {"type", "p"}, what);
        pressure_ = pressureModel::expression;
        pExpr_.reset(new positionExpression(pd, "p", false, what));
    }
    else
    {
        FatalIOErrorInFunction(pd)
            << "Unknown pressure type " << pt << " of region " << name_
            << " (valid: rotatingSquarePatch expression)"
            << exit(FatalIOError);
    }
}


Foam::scalar Foam::SPH::regionInitialConditions::patchPressure
(
    const point& x,
    const scalar rho0
) const
{
    // Incompressible pressure of a square patch of side L in rigid
    // rotation omega, p = 0 on its free boundary (Colagrossi 2005):
    // p = sum_{m,n odd} -32 rho omega^2
    //       / (m n pi^2 ((m pi/L)^2 + (n pi/L)^2)) sin(m pi x*/L) sin(n pi y*/L)
    const scalar L = patchL_;
    const scalar omega = patchOmega_;
    const point& c = patchCentre_;
    const scalar pi = constant::mathematical::pi;
    const scalar xs = x.x() - c.x() + 0.5*L, ys = x.y() - c.y() + 0.5*L;
    scalar p = 0;
    for (label m = 1; m < patchTerms_; m += 2)
    {
        const scalar sm = std::sin(m*pi*xs/L);
        for (label n = 1; n < patchTerms_; n += 2)
        {
            p += -32*rho0*omega*omega
               /(m*n*pi*pi*(sqr(m*pi/L) + sqr(n*pi/L)))
               *sm*std::sin(n*pi*ys/L);
        }
    }
    return p;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::regionInitialConditions::regionInitialConditions
(
    const dictionary& regionDict,
    const word& regionName,
    const bool fluid
)
:
    name_(regionName),
    dict_(regionDict),
    fluid_(fluid),
    velocity_(velocityModel::none),
    pressure_(pressureModel::none),
    velocityDict_(setupChecks::optionalSubDict(regionDict, "velocity")),
    pressureDict_(setupChecks::optionalSubDict(regionDict, "pressure")),
    U_(Zero),
    omega_(0),
    centre_(Zero),
    Utg_(0),
    L_(1),
    patchL_(1),
    patchOmega_(0),
    patchCentre_(Zero),
    patchTerms_(0)
{
    if (velocityDict_)
    {
        readVelocity(*velocityDict_);
    }
    if (pressureDict_)
    {
        readPressure(*pressureDict_);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::vectorField> Foam::SPH::regionInitialConditions::velocity
(
    const UList<point>& x
) const
{
    if (velocity_ == velocityModel::expression)
    {
        return Uexpr_->vectorValues(x);
    }
    auto tU = tmp<vectorField>::New(x.size(), Zero);
    vectorField& U = tU.ref();
    forAll(x, i)
    {
        const point& p = x[i];
        switch (velocity_)
        {
            case velocityModel::uniform:
                U[i] = U_;
                break;
            case velocityModel::rotation:
                U[i] = U_
                  + vector
                    (
                        -omega_*(p.y() - centre_.y()),
                        omega_*(p.x() - centre_.x()),
                        0
                    );
                break;
            case velocityModel::taylorGreen:
            {
                const scalar k2 = constant::mathematical::twoPi/L_;
                U[i] = vector
                (
                    -Utg_*std::cos(k2*p.x())*std::sin(k2*p.y()),
                     Utg_*std::sin(k2*p.x())*std::cos(k2*p.y()),
                     0
                );
                break;
            }
            default:
                break;
        }
    }
    return tU;
}


void Foam::SPH::regionInitialConditions::addPressure
(
    const UList<point>& x,
    const scalar rho0,
    UList<scalar>& p
) const
{
    if (!fluid_) return;
    if (velocity_ == velocityModel::taylorGreen)
    {
        const scalar k4 = 2*constant::mathematical::twoPi/L_;
        forAll(x, i)
        {
            p[i] +=
                -rho0*Utg_*Utg_/4*(std::cos(k4*x[i].x()) + std::cos(k4*x[i].y()));
        }
    }
    if (pressure_ == pressureModel::rotatingSquarePatch)
    {
        forAll(x, i)
        {
            p[i] += patchPressure(x[i], rho0);
        }
    }
    else if (pressure_ == pressureModel::expression)
    {
        const scalarField pe(pExpr_->scalarValues(x));
        forAll(x, i)
        {
            p[i] += pe[i];
        }
    }
}


Foam::tmp<Foam::scalarField> Foam::SPH::regionInitialConditions::density
(
    const equationOfState& eos,
    const UList<point>& x,
    const UList<scalar>& p
) const
{
    // A Tait density of a huge pressure overflows: a value to report, not
    // a SIGFPE
    setupChecks::fpeTrapPause pause;
    auto trho = tmp<scalarField>::New(p.size());
    scalarField& rho = trho.ref();
    const scalar scale =
        eos.rho0()*sqr(eos.c0()) + std::abs(eos.backgroundPressure());
    forAll(p, i)
    {
        rho[i] = eos.density(p[i]);
        const scalar pBack =
            std::isfinite(rho[i]) ? eos.pressure(rho[i]) : scalar(0);
        const bool ok =
            std::isfinite(p[i]) && std::isfinite(rho[i]) && rho[i] > 0
         && std::abs(pBack - p[i]) <= 1e-8*(std::abs(p[i]) + scale);
        if (!ok)
        {
            const dictionary& d = pressureDict_ ? *pressureDict_ : dict_;
            FatalIOErrorInFunction(d)
                << (pressureDict_ ? "Entry 'pressure' of region " : "Region ")
                << name_ << " in " << dict_.name() << ": the pressure "
                << p[i] << " Pa (background + hydrostatic + the region's)"
                << " at the particle at " << x[i] << " (x y z [m]) gives no"
                << " positive density through the inverse equation of state ("
                << eos.type() << ", rho0 " << eos.rho0() << ", c0 " << eos.c0()
                << ", backgroundPressure " << eos.backgroundPressure()
                << "): rho = " << rho[i] << ", p(rho) = " << pBack
                << ".  Raise the pressure (backgroundPressure) or c0"
                << exit(FatalIOError);
        }
    }
    return trho;
}


// ************************************************************************* //
