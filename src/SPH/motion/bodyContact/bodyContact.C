// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

#include "bodyContact.H"
#include "sphPoint.H"
#include "dictionaryCheck.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The restitution of the linear spring-dashpot that does not pull
//  (Schwager and Poeschel, Granular Matter 9, 2007) at damping ratio zeta:
//  x = e^(-zeta t) sin(w t)/w, w = sqrt(1 - zeta^2), ends where the force
//  x'' vanishes, w t = pi - atan2(2 zeta w, w^2 - zeta^2)
Foam::scalar clampedRestitution(const Foam::scalar zeta)
{
    const Foam::scalar w = std::sqrt(1 - zeta*zeta);
    const Foam::scalar t =
        (Foam::constant::mathematical::pi
       - std::atan2(2*zeta*w, w*w - zeta*zeta))/w;
    return -std::exp(-zeta*t)*(std::cos(w*t) - zeta/w*std::sin(w*t));
}

//- The damping ratio that gives the restitution e (bisection: the
//  restitution falls with zeta, from 1 at 0 to 0 at 1)
Foam::scalar dampingRatio(const Foam::scalar e)
{
    Foam::scalar lo = 0, hi = 1;
    for (int k = 0; k < 60; ++k)
    {
        const Foam::scalar mid = 0.5*(lo + hi);
        (clampedRestitution(mid) > e ? lo : hi) = mid;
    }
    return 0.5*(lo + hi);
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<int D>
Foam::scalar Foam::SPH::bodyContact<D>::touchingFraction() const
{
    // A particle at height dx over the lattice of the half-space y <= 0
    const scalar R = kernel_.support(h_);
    const label n = label(std::ceil(R/dx_)) + 1;
    scalar phi = 0;
    for (label a = -n; a <= n; ++a)
    {
        for (label b = 0; b <= n; ++b)
        {
            for (label c = (D == 3 ? -n : 0); c <= (D == 3 ? n : 0); ++c)
            {
                const scalar r =
                    dx_*std::sqrt(scalar(a*a + (b + 1)*(b + 1) + c*c));
                if (r < R) phi += V_*kernel_.W(r, h_);
            }
        }
    }
    return phi;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<int D>
Foam::SPH::bodyContact<D>::bodyContact
(
    const movingWalls& walls,
    const kernel& kern,
    const scalar h,
    const scalar dx,
    const scalar rho0,
    const scalar c0
)
:
    kernel_(kern),
    h_(h),
    dx_(dx),
    V_(std::pow(dx, D)),
    phi0_(0),
    coeffs_(walls.floating().size()),
    slot_(walls.names().size(), -1),
    nContacts_(0),
    maxDeltaT_(GREAT)
{
    phi0_ = touchingFraction();
    forAll(walls.floating(), b)
    {
        const label k = walls.floating()[b];
        slot_[k] = b;
        const bodyMotion& m = walls.motion(k);
        const dictionary& dict = m.dict().subOrEmptyDict("contact");
        dictionaryCheck::allowOnly(dict, entries());
        coefficients& c = coeffs_[b];
        c.stiffness =
            dict.getOrDefault<scalar>("stiffness", rho0*sqr(c0)*std::pow(dx, D - 2));
        const scalar e = dict.getOrDefault<scalar>("restitution", 0.5);
        c.friction = dict.getOrDefault<scalar>("friction", 0);
        c.slip = dict.getOrDefault<scalar>("slipVelocity", 1e-4*c0);
        const auto bad = [&](const char* key, const scalar v, const char* what)
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << key << "' of the contact of the floating body '"
                << m.name() << "' must be " << what << ", found " << v
                << exit(FatalIOError);
        };
        if (!(c.stiffness > 0)) bad("stiffness", c.stiffness, "positive");
        // (a dashpot that does not pull gives 0.135 at critical damping)
        if (!(e >= 0.15 && e <= 1)) bad("restitution", e, "in [0.15, 1]");
        if (!(c.friction >= 0)) bad("friction", c.friction, "zero or positive");
        if (!(c.slip > 0)) bad("slipVelocity", c.slip, "positive");
        c.zeta = dampingRatio(e);
        c.mass = m.mass();
        Info<< "Floating body " << m.name() << ": contact stiffness "
            << c.stiffness << ", restitution " << e << ", friction "
            << c.friction << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<int D>
void Foam::SPH::bodyContact<D>::add
(
    const particleSet<D>& ps,
    const cellList<D>& cells,
    const List<point>& centres,
    List<vector>& F,
    List<vector>& M
)
{
    typedef Vec<D> vec;
    const std::vector<double>& body = ps.scalarField(movingWalls::bodyField);
    const label nOwned = ps.nOwned;
    const label n = ps.size();

    // The owned particles of the floating bodies
    std::vector<label> mine;
    for (label i = 0; i < nOwned; ++i)
    {
        if (body[i] >= 0 && slot_[label(body[i])] >= 0) mine.push_back(i);
    }
    const label nMine = label(mine.size());

    const auto isOther = [&](const label i, const label j)
    {
        return ps.type[j] == wallParticle && body[j] != body[i];
    };

    // 1. phi, its gradient, the others' mean velocity, and the share of
    //    floating others in phi with their mean inverse mass
    std::vector<double> phi(nMine, 0), overlap(nMine, 0), share(nMine, 0);
    std::vector<double> invMass(nMine, 0);
    std::vector<vec> G(nMine, vec::zero()), Uo(nMine, vec::zero());
    #pragma omp parallel for schedule(static)
    for (label a = 0; a < nMine; ++a)
    {
        const label i = mine[a];
        double s = 0, sf = 0, im = 0;
        vec g = vec::zero(), u = vec::zero();
        cells.forNeighbours
        (
            ps.x[i], ps.x,
            [&](const label j, const vec& rij, const double r2)
            {
                if (!isOther(i, j) || r2 == 0) return;
                const double r = std::sqrt(r2);
                const double w = V_*kernel_.W(r, h_);
                s += w;
                g += (V_*kernel_.dWdr(r, h_)/r)*rij;
                u += w*ps.U[j];
                const label bj = body[j] >= 0 ? slot_[label(body[j])] : -1;
                if (bj >= 0)
                {
                    sf += w;
                    im += w/coeffs_[bj].mass;
                }
            }
        );
        phi[a] = s;
        G[a] = g;
        if (s > 0)
        {
            Uo[a] = (1.0/s)*u;
            share[a] = sf/s;
        }
        if (sf > 0) invMass[a] = im/sf;
        const double gm = mag(g);
        if (s > phi0_ && gm > 0) overlap[a] = (s - phi0_)/gm;
    }

    // Particles in contact per body
    labelList inContact(coeffs_.size(), 0);
    for (label a = 0; a < nMine; ++a)
    {
        if (overlap[a] > 0) ++inContact[slot_[label(body[mine[a]])]];
    }
    nContacts_ = sum(inContact);
    // The contact's frequency sqrt(k N_c/M) resolved by the next step
    maxDeltaT_ = GREAT;
    forAll(inContact, b)
    {
        if (inContact[b] == 0) continue;
        const coefficients& k = coeffs_[b];
        maxDeltaT_ =
            min(maxDeltaT_, 0.5*std::sqrt(k.mass/(k.stiffness*inContact[b])));
    }
    if (nContacts_ == 0) return;

    // 2. Each contact's normal force over |G| (c) and its friction force
    std::vector<double> c(n, 0), phiAll(n, 0);
    std::vector<vec> Ft(n, vec::zero());
    #pragma omp parallel for schedule(static)
    for (label a = 0; a < nMine; ++a)
    {
        if (!(overlap[a] > 0)) continue;
        const label i = mine[a];
        const label b = slot_[label(body[i])];
        const coefficients& k = coeffs_[b];
        const double gm = mag(G[a]);
        const vec nrm = (-1.0/gm)*G[a];
        const vec du = ps.U[i] - Uo[a];
        const double un = dot(du, nrm);
        // Against another floating body each side gives half the spring
        // and dashpot, the dashpot sized by the two bodies' reduced mass
        const double half = 1 - 0.5*share[a];
        const double mEff =
            1.0/(1.0/k.mass + share[a]*invMass[a])/inContact[b];
        const double eta =
            half*2*k.zeta*std::sqrt(k.stiffness*mEff);
        const double Fn =
            std::max(0.0, half*k.stiffness*overlap[a] - eta*un);
        c[i] = Fn/gm;
        phiAll[i] = phi[a];
        if (k.friction > 0)
        {
            const vec ut = du - un*nrm;
            Ft[i] =
                (-k.friction*Fn/std::sqrt(magSqr(ut) + sqr(k.slip)))*ut;
        }
    }
    for (label e = nOwned; e < n; ++e)
    {
        const label src = ps.haloSource[e - nOwned];
        c[e] = c[src];
        Ft[e] = Ft[src];
        phiAll[e] = phiAll[src];
    }

    // 3. The pair forces: i's own contact and, where j floats, j's
    //    reaction; the moment at each pair's midpoint
    std::vector<vector> f(nMine, Zero), mom(nMine, Zero);
    #pragma omp parallel for schedule(dynamic, 16)
    for (label a = 0; a < nMine; ++a)
    {
        const label i = mine[a];
        point ci(centres[slot_[label(body[i])]]);
        if (D == 2) ci.z() = 0;
        const point xi(toPoint<D>(ps.x[i]));
        vector fi(Zero), mi(Zero);
        cells.forNeighbours
        (
            ps.x[i], ps.x,
            [&](const label j, const vec& rij, const double r2)
            {
                if (!isOther(i, j) || r2 == 0) return;
                if (c[i] == 0 && c[j] == 0) return;
                const double r = std::sqrt(r2);
                vec fij = (-(c[i] + c[j])*V_*kernel_.dWdr(r, h_)/r)*rij;
                const double w = V_*kernel_.W(r, h_);
                if (c[i] > 0 && phiAll[i] > 0) fij += (w/phiAll[i])*Ft[i];
                if (c[j] > 0 && phiAll[j] > 0) fij -= (w/phiAll[j])*Ft[j];
                const vector fp(toPoint<D>(fij));
                fi += fp;
                mi += ((xi - 0.5*toPoint<D>(rij)) - ci) ^ fp;
            }
        );
        f[a] = fi;
        mom[a] = mi;
    }
    for (label a = 0; a < nMine; ++a)
    {
        const label b = slot_[label(body[mine[a]])];
        F[b] += f[a];
        M[b] += mom[a];
    }
}


template<int D>
Foam::wordList Foam::SPH::bodyContact<D>::entries()
{
    return wordList({"stiffness", "restitution", "friction", "slipVelocity"});
}


// * * * * * * * * * * * * * * Explicit Instantiation  * * * * * * * * * * //

template class Foam::SPH::bodyContact<2>;
template class Foam::SPH::bodyContact<3>;

// ************************************************************************* //
