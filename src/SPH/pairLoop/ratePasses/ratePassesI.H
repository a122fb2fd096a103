/*---------------------------------------------------------------------------*\
Description
    Definitions of ratePasses.H, included by the per-kernel translation
    units only.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_ratePassesI_H
#define SPH_ratePassesI_H

#include "ratePasses.H"
#include "fusedLoop.H"
#include "typeList.H"
#include "continuityTerm.H"
#include "pressureGradientTerm.H"
#include "kernelSumsTerm.H"
#include "renormalisationTerm.H"
#include "viscosityTypes.H"
#include "densityDiffusionTypes.H"
#include "particleShiftingTypes.H"
#include "shiftCorrectionTerm.H"
#include "densitySummationTerm.H"
#include "wallBoundaryTypes.H"
#include <type_traits>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace detail
{

//- The rate loop over a given list of terms
template<int D, class... Terms>
void rateLoop
(
    const gatheredKernel<D>& kern,
    const evaluationState<D>& s,
    const cellList<D>& cells,
    const Terms&... terms
)
{
    typedef Vec<D> vec;
    particleSet<D>& ps = s.ps;
    vec* __restrict__ a = ps.vectorField("dUdt").data();
    double* __restrict__ dr = ps.scalarField("dRhodt").data();
    const std::uint8_t* __restrict__ type = ps.type.data();
    const bool wallRates = s.wallRates;
    const vec g = s.g;

    fusedLoop<D>
    (
        cells, ps.x, s.V(), ps.nOwned, ps.ranges, kern,
        [=](const label i) { return type[i] == fluidParticle || wallRates; },
        everyParticle(),
        [=](const label i, particleRates<D>& out)
        {
            out.dUdt = type[i] == fluidParticle ? g : vec::zero();
            out.dRhodt = 0;
        },
        [=](const label i, const particleRates<D>& out)
        {
            a[i] = out.dUdt;
            dr[i] = out.dRhodt;
        },
        [=](const label i)
        {
            a[i] = vec::zero();
            dr[i] = 0;
        },
        terms...
    );
}


//- A pre-pass: the term over the particles it selects (scan: whether to
//  visit the neighbours of a selected one)
template<int D, class Term, class Scan>
void prePassLoop
(
    const gatheredKernel<D>& kern,
    const evaluationState<D>& s,
    const cellList<D>& cells,
    const Term& term,
    const Scan& scan
)
{
    fusedLoop<D>
    (
        cells, s.ps.x, s.V(), s.ps.nOwned, s.ps.ranges, kern,
        [&](const label i) { return term.selects(i); },
        scan,
        [](const label, particleRates<D>&) {},
        noStore(),
        [](const label) {},
        term
    );
}


//- The models' pre-passes; returns whether the case has any (the same
//  answer on every rank: the halos' refresh after them is collective)
template<int D>
bool prePasses
(
    const gatheredKernel<D>& kern,
    const schemeModels& models,
    const evaluationState<D>& s,
    cellList<D>& cells
)
{
    particleSet<D>& ps = s.ps;
    bool ran = false;

    visitType<wallBoundaryTypes>
    (
        models.walls,
        [&](const auto& walls)
        {
            typedef std::decay_t<decltype(walls)> model;
            if constexpr (model::hasPrePass)
            {
                ran = true;
                // (no wall here: nothing to do, unless a parallel run,
                // whose walls may be on other ranks)
                if (ps.nFluid() == ps.nOwned && !ps.remote) return;
                // The flags of the halos too in a parallel run: those from
                // other ranks go back to their owners
                walls.nearWall().assign(ps.remote ? ps.size() : ps.nOwned, 0);
                if (walls.mirror()) walls.normals().assign(D*ps.nOwned, 0);
                // Wall particles with no fluid in the cells around (most
                // of a 3D tank's walls) are not scanned
                cells.countMarked(ps.type.data(), fluidParticle);
                const typename model::template prePassTerm<D> term
                (
                    walls, s, models.eos
                );
                prePassLoop<D>
                (
                    kern, s, cells, term,
                    [&](const label i)
                    {
                        return cells.anyMarkedAround(ps.x[i]);
                    }
                );
                if (ps.remote)
                {
                    ps.remote->reverseOr(walls.nearWall());
                    walls.nearWall().resize(ps.nOwned);
                }
                if (walls.mirror())
                {
                    kern.visit
                    (
                        [&](const auto& K) { walls.mirrorVelocity(K, s, cells); }
                    );
                }
            }
        }
    );

    visitType<densityDiffusionTypes>
    (
        models.diffusion,
        [&](const auto& diffusion)
        {
            typedef std::decay_t<decltype(diffusion)> model;
            if constexpr (model::hasPrePass)
            {
                const typename model::template prePassTerm<D> term
                (
                    diffusion, s
                );
                prePassLoop<D>(kern, s, cells, term, everyParticle());
                ran = true;
            }
        }
    );

    return ran;
}


//- Density by summation of the fluid particles, with their pressure and
//  volume (densityEquation summation)
template<int D>
void densitySummation
(
    const gatheredKernel<D>& kern,
    const schemeModels& models,
    const evaluationState<D>& s,
    const cellList<D>& cells
)
{
    particleSet<D>& ps = s.ps;
    const densitySummationTerm<D> term(s, kern.W0());
    prePassLoop<D>(kern, s, cells, term, everyParticle());

    // Set after the pass: the pass reads the volumes
    const std::vector<double>& rhoSum = ps.scalarField("rhoSum");
    std::vector<double>& V = ps.scalarField("V");
    const label n = ps.nOwned;
    #pragma omp parallel
    {
        label b, e;
        ps.ranges.range(n, b, e);
        for (label i = b; i < e; ++i)
        {
            if (ps.type[i] != fluidParticle) continue;
            ps.rho[i] = rhoSum[i];
            ps.p[i] = models.eos.pressure(rhoSum[i]);
            V[i] = ps.m[i]/rhoSum[i];
        }
    }
    if (ps.haloed()) ps.updateHalos();
}

} // End namespace detail


template<int D>
void evaluatePasses
(
    const gatheredKernel<D>& kern,
    const schemeModels& models,
    const evaluationState<D>& s,
    cellList<D>& cells,
    const bool rates
)
{
    particleSet<D>& ps = s.ps;

    if (models.summationDensity)
    {
        detail::densitySummation<D>(kern, models, s, cells);
    }
    if (detail::prePasses<D>(kern, models, s, cells) && ps.haloed())
    {
        ps.updateHalos();
    }
    if (!rates) return;

    // Shared sums, compiled in only where an option needs them: the kernel
    // sums for shifting, the diffusion's surface fade and TIC; the
    // renormalisation matrix for the kernel corrections, TIC and the
    // difference pressure gradient (its free-surface indicator).  The
    // matrix comes with the kernel sums (TIC needs both; the kernel
    // corrections alone pay for the sums rather than the build for one
    // more instantiation per combination)
    const bool matrix =
        models.kgcContinuity || models.kgcMomentum || models.tic
     || models.pressureDifference;
    const bool kernelSums =
        models.shifting.needsKernelSums()
     || models.diffusion.surfaceFade()
     || matrix;

    // The gradients of a consistent shift (shiftCorrectionTerm)
    const bool correct =
        models.shifting.consistent() && models.shifting.needsKernelSums();

    const continuityTerm<D> continuity(s, models.kgcContinuity);
    // The trace only, where no matrix is formed
    const continuityTerm<D, false> continuityTrace(s, false);
    const pressureGradientTerm<D> pressure
    (
        s, models.tic, models.kgcMomentum, models.pressureDifference
    );

    visitType<viscosityTypes>(models.viscosity, [&](const auto& vm)
    {
    visitType<densityDiffusionTypes>(models.diffusion, [&](const auto& dm)
    {
    visitType<particleShiftingTypes>(models.shifting, [&](const auto& sm)
    {
    visitIndex<2>(kernelSums, [&](auto withSums)
    {
    visitIndex<2>(matrix, [&](auto withMatrix)
    {
    visitIndex<2>(correct, [&](auto withCorrection)
    {
        typedef typename std::decay_t<decltype(vm)>::template term<D> vTerm;
        typedef typename std::decay_t<decltype(dm)>::template term<D> dTerm;
        typedef typename std::decay_t<decltype(sm)>::template term<D> sTerm;
        constexpr bool S = decltype(withSums)::value;
        constexpr bool M = decltype(withMatrix)::value;
        constexpr bool C = decltype(withCorrection)::value;
        constexpr bool noShift = std::is_same<sTerm, emptyTerm<D>>::value
            && std::is_same<std::decay_t<decltype(sm)>,
                   shiftingModels::noShifting>::value;
        // The gradients of a consistent shift, only where it shifts
        typedef std::conditional_t
        <
            C && !noShift, shiftCorrectionTerm<D>, emptyTerm<D>
        > cTerm;

        // A shifting term reads the kernel sums, the matrix comes with
        // them: never selected without; a correction with a shift only
        if constexpr
        (
            (S || std::is_same<sTerm, emptyTerm<D>>::value) && (S || !M)
         && (!C || (S && !noShift))
        )
        {
            const vTerm viscous(vm, s);
            const dTerm diffusion(dm, s);
            const sTerm shifting(sm, s, kern);
            const cTerm correction(sm, s, kern);
            if constexpr (S && M)
            {
                detail::rateLoop<D>
                (
                    kern, s, cells,
                    renormalisationTerm<D>(s, models.kgcContinuity || models.kgcMomentum),
                    kernelSumsTerm<D>(s, kern.W0()),
                    shifting, correction, continuity, viscous, diffusion,
                    pressure
                );
            }
            else if constexpr (S)
            {
                detail::rateLoop<D>
                (
                    kern, s, cells,
                    kernelSumsTerm<D>(s, kern.W0()),
                    shifting, correction, continuityTrace, viscous,
                    diffusion, pressure
                );
            }
            else
            {
                detail::rateLoop<D>
                (
                    kern, s, cells,
                    shifting, continuityTrace, viscous, diffusion, pressure
                );
            }
            if (models.summationDensity)
            {
                // The density is the kernel sum's, not integrated
                std::vector<double>& dr = ps.scalarField("dRhodt");
                const label n = ps.nOwned;
                #pragma omp parallel
                {
                    label b, e;
                    ps.ranges.range(n, b, e);
                    for (label i = b; i < e; ++i) dr[i] = 0;
                }
            }
        }
    });
    });
    });
    });
    });
    });
}


template<int D>
void wallGuardPass
(
    const gatheredKernel<D>& kern,
    const schemeModels& models,
    particleSet<D>& ps,
    const cellList<D>& cells,
    const double dx
)
{
    visitType<wallBoundaryTypes>
    (
        models.walls,
        [&](const auto& walls)
        {
            typedef std::decay_t<decltype(walls)> model;
            if constexpr (model::hasGuard)
            {
                kern.visit
                (
                    [&](const auto& K) { walls.guard(K, ps, cells, dx); }
                );
            }
        }
    );
}

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
