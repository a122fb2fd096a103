/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::wallBoundaries::adamiWall::prePassTerm

Description
    The extrapolation of Adami et al. (2012) for each wall particle w from
    its fluid neighbours f (formula in adamiWall.H):

        p_w  = (sum_f p_f W_wf + (g - a_w).sum_f rho_f x_wf W_wf)/sum_f W_wf
               [clipped at p_b with noTension]
        rho_w = rho(p_w),  V_w = m_w/rho_w
        Uw_w = 2 u_w - u~_w (no slip) or u~_w (free slip),
        u~_w = sum_f u_f W_wf/sum_f W_wf
    (a turning wall adds omega x (x~_w - x_w) to the no-slip Uw_w, x~_w the
    fluid centroid: a fluid turning with the wall sees no shear, see
    wallSpin.H)

    (a_w the acceleration of a moving wall, field aWall, zero for a fixed
    one) and, for a wall with no fluid in its support, p_b, rho0 and u_w.  The
    fluid neighbours of a wall are flagged (nearWall) for the guard.

    guard: see adamiWall::guard.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_wallBoundaries_adamiWallTerm_H
#define SPH_wallBoundaries_adamiWallTerm_H

#include "adamiWall.H"
#include "equationOfState.H"
#include "evaluationState.H"
#include "pairTerm.H"
#include "renormalisationTerm.H"
#include "wallSpin.H"
#include "neighbourGather.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace wallBoundaries
{

template<int D>
class adamiWall::prePassTerm
{
    typedef Vec<D> vec;

    // Not restrict: the wall entries of p, rho, Uw and V are written here
    // while the fluid entries are read
    particleSet<D>& ps_;
    double* V_;
    const equationOfState& eos_;
    vec g_;
    bool noSlip_;
    bool noTension_;
    double pb_;
    double rho0_;
    std::uint8_t* near_;

    // Accelerations of the wall particles (moving walls; null: all fixed)
    const vec* aw_;

    // Rotation rates of the wall particles (moving walls; null: all fixed)
    const double* spin_;
    // Normals toward the fluid centroid (velocityExtrapolation mirror)
    double* normal_;

public:

    static constexpr bool needsW = true;

    //- Only the fluid neighbours are visited (pairTerm.H): the points the
    //  pre-pass marks in the cell list (countMarked, ratePassesI.H)
    static constexpr bool filtersNeighbours = true;
    static constexpr bool visitsMarkedOnly = true;

    struct accumulator
    {
        double sumW;
        double sumPW;
        vec sumRhoRW;
        vec sumUW;
        vec sumRW;
    };

    prePassTerm
    (
        const adamiWall& model,
        const evaluationState<D>& s,
        const equationOfState& eos
    )
    :
        ps_(s.ps),
        V_(s.ps.scalarField("V").data()),
        eos_(eos),
        g_(s.g),
        noSlip_(model.noSlip()),
        noTension_(model.noTension()),
        pb_(eos.backgroundPressure()),
        rho0_(eos.rho0()),
        near_(model.nearWall().data()),
        aw_
        (
            s.ps.hasVector("aWall") ? s.ps.vectorField("aWall").data() : nullptr
        ),
        spin_(noSlip_ ? wallSpinData<D>(s.ps) : nullptr),
        normal_(model.mirror() ? model.normals().data() : nullptr)
    {}

    //- Computed for the wall particles
    inline bool selects(const label i) const
    {
        return ps_.type[i] == wallParticle;
    }

    //- From their fluid neighbours
    inline bool visits(const label j) const
    {
        return ps_.type[j] == fluidParticle;
    }

    inline void begin(const label, accumulator& acc) const
    {
        acc.sumW = 0;
        acc.sumPW = 0;
        acc.sumRhoRW = vec::zero();
        acc.sumUW = vec::zero();
        acc.sumRW = vec::zero();
    }

    inline void pair(accumulator& acc, const pairGeometry<D>& g) const
    {
        const label j = g.j;
        if (ps_.type[j] != fluidParticle) return;
        // Fluid within the support of a wall: checked by the guard after
        // the step (the same value from every writer)
        // (a local halo flags its source, one from another rank its own
        // entry: parallelDomain sends it back)
        const label n = ps_.nOwned;
        const label src =
            j < n || j - n >= ps_.nLocalHalos() ? j : ps_.haloSource[j - n];
        #pragma omp atomic write
        near_[src] = 1;
        const double W = g.W;
        acc.sumW += W;
        acc.sumPW += ps_.p[j]*W;
        acc.sumRhoRW += (ps_.rho[j]*W)*g.rij;
        acc.sumUW += W*ps_.U[j];
        if (normal_ || spin_) acc.sumRW += W*g.rij;
    }

    template<class Sums>
    inline void finish
    (
        const label i,
        accumulator& acc,
        const Sums&,
        particleRates<D>&
    ) const
    {
        if (acc.sumW > 0)
        {
            const vec gw = aw_ ? g_ - aw_[i] : g_;
            ps_.p[i] = (acc.sumPW + dot(gw, acc.sumRhoRW))/acc.sumW;
            if (noTension_ && ps_.p[i] < pb_) ps_.p[i] = pb_;
            ps_.rho[i] = eos_.density(ps_.p[i]);
            const vec ut = (1.0/acc.sumW)*acc.sumUW;
            ps_.Uw[i] = noSlip_ ? 2.0*ps_.U[i] - ut : ut;
            if (spin_)
            {
                // A turning wall: the body's velocity at the fluid
                // centroid, x_f - x_w = -sumRW/sumW (wallSpin.H)
                ps_.Uw[i] += wallSpin<D>(spin_, i, (-1.0/acc.sumW)*acc.sumRW);
            }
            // rij = x_w - x_f: the centroid lies along -sumRW
            const double mr = mag(acc.sumRW);
            if (normal_ && mr > 0)
            {
                for (int d = 0; d < D; ++d)
                {
                    normal_[D*i + d] = -acc.sumRW[d]/mr;
                }
            }
        }
        else
        {
            ps_.p[i] = pb_;
            ps_.rho[i] = rho0_;
            ps_.Uw[i] = ps_.U[i];
        }
        V_[i] = ps_.m[i]/ps_.rho[i];
    }
};


template<int D, class Kernel>
void adamiWall::mirrorVelocity
(
    const Kernel& kern,
    const evaluationState<D>& s,
    const cellList<D>& cells
) const
{
    typedef Vec<D> vec;

    particleSet<D>& ps = s.ps;
    const label n = ps.nOwned;
    if (normal_.size() != size_t(D*n)) return;
    const auto& type = ps.type;
    const double* V = s.V();
    const double halfDx = 0.5*s.dx;
    const double lateral2 = halfDx*halfDx;
    const double* spin = wallSpinData<D>(ps);

    #pragma omp parallel for schedule(dynamic, 64)
    for (label i = 0; i < n; ++i)
    {
        if (type[i] != wallParticle) continue;
        vec nw;
        for (int d = 0; d < D; ++d) nw[d] = normal_[D*i + d];
        if (!(magSqr(nw) > 0)) continue;
        const vec xw = ps.x[i];

        // Distance to the wall surface: the wall particle farthest toward
        // the fluid on the normal line, plus half a spacing
        double depth = 0;
        cells.forNeighbours
        (
            xw, ps.x,
            [&](const label j, const vec& rij, const double r2)
            {
                if (type[j] != wallParticle) return;
                const double sj = -dot(rij, nw);
                if (sj > depth && r2 - sj*sj < lateral2) depth = sj;
            }
        );
        const vec xm = xw + (2.0*(depth + halfDx))*nw;

        // Shepard sums and the gradient sums of the fluid around x_m
        double sumW = 0;
        vec sumRW = vec::zero(), sumUW = vec::zero(), sumGV = vec::zero();
        double A[D][D] = {}, B[D][D] = {};
        cells.forNeighbours
        (
            xm, ps.x,
            [&](const label j, const vec& rmj, const double r2)
            {
                if (type[j] != fluidParticle) return;
                const double r = std::sqrt(r2);
                const double W = kern.W(r);
                // grad_m W_mj V_j, with rmj = x_m - x_j
                const vec gV = (kern.F(r)*V[j])*rmj;
                sumW += W;
                sumRW -= W*rmj;
                sumUW += W*ps.U[j];
                sumGV += gV;
                for (int a = 0; a < D; ++a)
                {
                    for (int b = 0; b < D; ++b)
                    {
                        A[a][b] -= rmj[a]*gV[b];
                        B[a][b] += ps.U[j][a]*gV[b];
                    }
                }
            }
        );
        if (!(sumW > 0)) continue;
        const vec um = (1.0/sumW)*sumUW;
        const vec cm = (1.0/sumW)*sumRW;
        // Centred on the centroid, so that u^_m - G c_m is exact for a
        // linear field: M = A - c (x) sum grad W V, N = B - u^ (x) sum grad W V
        double M[D][D], L[D][D];
        for (int a = 0; a < D; ++a)
        {
            for (int b = 0; b < D; ++b)
            {
                M[a][b] = A[a][b] - cm[a]*sumGV[b];
                B[a][b] -= um[a]*sumGV[b];
            }
        }
        vec ufm = um;
        if (invertRenormalisation<D>(M, L))
        {
            // G = N L; u(x_m) = u^ - G c
            for (int a = 0; a < D; ++a)
            {
                for (int c = 0; c < D; ++c)
                {
                    double G = 0;
                    for (int b = 0; b < D; ++b) G += B[a][b]*L[b][c];
                    ufm[a] -= G*cm[c];
                }
            }
        }
        ps.Uw[i] = noSlip_ ? 2.0*ps.U[i] - ufm : ufm;
        if (noSlip_ && spin)
        {
            // A turning wall: the body's velocity at x_m (wallSpin.H)
            ps.Uw[i] += wallSpin<D>(spin, i, xm - xw);
        }
    }
}


template<int D, class Kernel>
void adamiWall::guard
(
    const Kernel& kern,
    particleSet<D>& ps,
    const cellList<D>& cells,
    const double dx
) const
{
    typedef Vec<D> vec;

    const label n = ps.nOwned;
    if (nearWall_.size() != size_t(n)) return;
    const auto& type = ps.type;
    const std::vector<double>& V = ps.scalarField("V");
    const double halfDx = 0.5*dx;
    label nFixed = 0;
    // Open boundaries' buffer particles move as their boundary imposes
    const std::vector<double>* buffer =
        ps.hasScalar("openBoundary") ? &ps.scalarField("openBoundary") : nullptr;

    // Where nothing has moved since the cell list was built (no shifting,
    // no open boundary), the neighbours are gathered as the pair loops
    // gather them: the same list, from the sorted positions, vectorised
    const bool gathered = cells.unmoved(ps.x);

    #pragma omp parallel reduction(+: nFixed)
    {
        // (each thread's, kept between steps: no allocation per step)
        static thread_local pairBuffer<D> buf;
        static thread_local std::vector<label> walls;

        #pragma omp for schedule(dynamic, 64)
        for (label i = 0; i < n; ++i)
        {
            if (!nearWall_[i] || type[i] != fluidParticle) continue;
            if (buffer && (*buffer)[i] >= 0) continue;
            const vec xi = ps.x[i];
            vec gW = vec::zero();
            double best = GREAT;
            label jw = -1;
            const auto add = [&](const label j, const vec& rij, const double r2)
            {
                gW += (kern.F(std::sqrt(r2))*V[j])*rij;
                if (r2 < best) { best = r2; jw = j; }
            };
            if (gathered)
            {
                label padded = 0;
                const label nb =
                    gatherNeighbours<D>(cells, ps.x.data(), i, buf, padded);
                // The walls among them (no branch per neighbour: fluid and
                // wall alternate unpredictably), in the list's order
                walls.resize(nb);
                label nw = 0;
                for (label q = 0; q < nb; ++q)
                {
                    walls[nw] = q;
                    nw += label(type[buf.j[q]] == wallParticle);
                }
                for (label w = 0; w < nw; ++w)
                {
                    const label q = walls[w];
                    vec rij;
                    for (int d = 0; d < D; ++d) rij[d] = buf.rij[d][q];
                    add(buf.j[q], rij, buf.r2[q]);
                }
            }
            else
            {
                cells.forNeighbours
                (
                    xi, ps.x,
                    [&](const label j, const vec& rij, const double r2)
                    {
                        if (type[j] == wallParticle) add(j, rij, r2);
                    }
                );
            }
            const double g = mag(gW);
            if (jw < 0 || !(g > 0)) continue;
            // Unit normal out of the wall (grad_i W points toward the walls)
            const vec nw = (-1.0/g)*gW;
            // Distance to the wall surface, half a spacing beyond the nearest
            // wall particle's centre
            const double d = dot(xi - ps.x[jw], nw) - halfDx;
            if (d < 0)
            {
                ps.x[i] = xi - d*nw;
                // The velocity into the wall, relative to a moving one
                const double un = dot(ps.U[i] - ps.U[jw], nw);
                if (un < 0) ps.U[i] -= un*nw;
                ++nFixed;
            }
        }
    }
    guardCount_ += nFixed;
}

} // End namespace wallBoundaries
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
