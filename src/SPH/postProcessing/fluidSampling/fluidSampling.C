// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "fluidSampling.H"
#include "kernelDispatch.H"
#include "viscosityTypes.H"
#include "pressureGradientTerm.H"
#include "PstreamReduceOps.H"
#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<int D>
Foam::SPH::fluidSampling<D>::fluidSampling
(
    const sphSettings& settings,
    const particleSet<D>& ps,
    const Vec<D>& g,
    const autoPtr<parallelDomain<D>>& domain,
    const std::function<void()>& prepare
)
:
    settings_(settings),
    ps_(ps),
    dx_(settings.dx()),
    h_(settings.h()),
    g_(g),
    domain_(domain),
    prepare_(prepare)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<int D>
void Foam::SPH::fluidSampling<D>::buildSearch(cellList<D>& cl) const
{
    if (prepare_) prepare_();
    cl.build(ps_.x, ps_.size(), settings_.kern().support(h_));
}


template<int D>
template<class K, class Select>
void Foam::SPH::fluidSampling<D>::wallForceLoop
(
    const K& kern,
    const cellList<D>& cl,
    const Select& select,
    const point& CofR,
    vector& Fp,
    vector& Fv,
    vector& Mp,
    vector& Mv,
    label& nWall
) const
{

    // The force of fluid f on wall w is minus m_f times the pair terms of
    // the momentum equation of f (the pressure term's symmetric sum, the
    // viscosity's pair acceleration with the wall velocity Uw_w)
    const evaluationState<D> s
    {
        const_cast<particleSet<D>&>(ps_), h_, dx_, settings_.eos().c0(), settings_.eos().rho0(),
        g_, settings_.walls().evolvesDensity()
    };
    visitType<viscosityTypes>
    (
        settings_.viscosity(),
        [&](const auto& vm)
        {
            typedef typename std::decay_t<decltype(vm)>::template term<D> vTerm;
            const vTerm viscous(vm, s);
            for (label w = 0; w < ps_.nOwned; ++w)
            {
                if (ps_.type[w] != wallParticle) continue;
                point xw(Zero);
                for (int d = 0; d < D; ++d) xw[d] = ps_.x[w][d];
                if (!select(w, xw)) continue;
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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<int D>
Foam::scalar Foam::SPH::fluidSampling<D>::fluidMass() const
{
    double M = 0;
    for (label i = 0; i < ps_.nOwned; ++i)
    {
        if (ps_.type[i] == fluidParticle) M += ps_.m[i];
    }
    if (domain_) reduce(M, sumOp<double>());
    return M;
}


template<int D>
void Foam::SPH::fluidSampling<D>::sampleFluid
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
        settings_.kern(), h_,
        [&](const auto& K)
        {
            const label me = Pstream::myProcNo();
            #pragma omp parallel for schedule(dynamic, 64)
            for (label pi = 0; pi < np; ++pi)
            {
                vec xp;
                for (int d = 0; d < D; ++d) xp[d] = points[pi][d];
                if (domain_ && domain_->ownerOf(xp) != me)
                {
                    // (another rank's point)
                    gamma[pi] = p[pi] = rho[pi] = 0;
                    U[pi] = Zero;
                    continue;
                }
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
    if (domain_)
    {
        Pstream::listCombineGather(gamma, plusEqOp<scalar>());
        Pstream::listCombineGather(p, plusEqOp<scalar>());
        Pstream::listCombineGather(rho, plusEqOp<scalar>());
        Pstream::listCombineGather(U, plusEqOp<vector>());
        Pstream::listCombineScatter(gamma);
        Pstream::listCombineScatter(p);
        Pstream::listCombineScatter(rho);
        Pstream::listCombineScatter(U);
    }
}


template<int D>
Foam::label Foam::SPH::fluidSampling<D>::wallForce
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
    cellList<D> cl;
    buildSearch(cl);
    visitKernel<D>
    (
        settings_.kern(), h_,
        [&](const auto& K)
        {
            this->wallForceLoop
            (
                K, cl,
                // 2D: the box spans z = 0
                [&](const label, const point& xw) { return box.contains(xw); },
                c, pressureForce, viscousForce,
                pressureMoment, viscousMoment, nWall
            );
        }
    );
    if (domain_)
    {
        reduce(pressureForce, sumOp<vector>());
        reduce(viscousForce, sumOp<vector>());
        reduce(pressureMoment, sumOp<vector>());
        reduce(viscousMoment, sumOp<vector>());
        reduce(nWall, sumOp<label>());
    }
    return nWall;
}


template<int D>
Foam::label Foam::SPH::fluidSampling<D>::bodyForce
(
    const label k,
    const point& CofR,
    vector& force,
    vector& moment,
    const cellList<D>* cells
) const
{
    vector Fp(Zero), Fv(Zero), Mp(Zero), Mv(Zero);
    label nWall = 0;
    point c(CofR);
    if (D == 2) c.z() = 0;
    const std::vector<double>& body = ps_.scalarField("body");
    cellList<D> own;
    if (!cells) buildSearch(own);
    const cellList<D>& cl = cells ? *cells : own;
    visitKernel<D>
    (
        settings_.kern(), h_,
        [&](const auto& K)
        {
            this->wallForceLoop
            (
                K, cl,
                [&](const label w, const point&) { return label(body[w]) == k; },
                c, Fp, Fv, Mp, Mv, nWall
            );
        }
    );
    force = Fp + Fv;
    moment = Mp + Mv;
    return nWall;
}


template<int D>
void Foam::SPH::fluidSampling<D>::fluidEnergies
(
    scalar& kinetic,
    scalar& potential,
    scalar& internal
) const
{
    const equationOfState& eos = settings_.eos();
    double K = 0, P = 0, E = 0;
    for (label i = 0; i < ps_.nOwned; ++i)
    {
        if (ps_.type[i] != fluidParticle) continue;
        const double m = ps_.m[i];
        K += 0.5*m*magSqr(ps_.U[i]);
        P -= m*dot(g_, ps_.x[i]);
        E += m*eos.internalEnergy(ps_.rho[i]);
    }
    if (domain_)
    {
        reduce(K, sumOp<double>());
        reduce(P, sumOp<double>());
        reduce(E, sumOp<double>());
    }
    kinetic = K;
    potential = P;
    internal = E;
}


// * * * * * * * * * * * * * * Explicit Instantiation  * * * * * * * * * * //

template class Foam::SPH::fluidSampling<2>;
template class Foam::SPH::fluidSampling<3>;

// ************************************************************************* //
