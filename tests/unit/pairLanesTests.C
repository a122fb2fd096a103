/*---------------------------------------------------------------------------*\
Description
    The lanes of the fused pair loop (pairLanes.H, neighbourGather.H):
    - the AVX-512 and the scalar neighbour lists are the same, bit for bit,
      and both are the brute-force neighbour set (in the cells' order);
    - the rates of the lane form of every term with one (continuity,
      pressure gradient, artificial, laminar and the Monaghan
      viscosities, Fourtakas,
      Molteni-Colagrossi and Antuono diffusion, kernel sums, delta-plus
      shifting, the renormalisation matrix of the kernel corrections and
      TIC) are those of the one-by-one loop over the same neighbours,
      to round-off (the lanes sum in another order);
    - so are the shifting sums written to fields (delta-plus, transport
      velocity, the gradients of a consistent shift) and the pre-passes
      with lanes: Antuono's renormalised density gradient (the matrix M and
      the gradient sums in lanes), the density by summation.
    - in single precision (pairPrecision mixed) the lanes' rates are the
      double ones to float round-off, also far from the origin.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "pairTermTestHelpers.H"
#include "neighbourGather.H"
#include "artificialViscosityTerm.H"
#include "laminarViscosityTerm.H"
#include "monaghanClearyViscosityTerm.H"
#include "monaghanGingoldTerm.H"
#include "fourtakas.H"
#include "molteniColagrossi.H"
#include "deltaPlusShiftingTerm.H"
#include "antuonoTerm.H"
#include "transportVelocityShiftingTerm.H"
#include "shiftCorrectionTerm.H"
#include "densitySummationTerm.H"

#include <gtest/gtest.h>
#include <algorithm>

using namespace sphTest;

namespace
{

//- A term with no lane form: its presence makes the loop visit the
//  neighbours one by one
template<int D>
struct oneByOne
{
    static constexpr bool needsW = false;
    struct accumulator {};
    inline void begin(const label, accumulator&) const {}
    inline void pair(accumulator&, const pairGeometry<D>&) const {}
    template<class Sums>
    inline void finish
    (
        const label, accumulator&, const Sums&, particleRates<D>&
    ) const
    {}
};


//- A jittered block with a shear-and-rotation velocity, a density
//  perturbation, the pressure of the linear EOS, and a layer of wall
//  particles at the bottom (the diffusion skips wall neighbours)
template<int D>
std::array<int, D> lanesBlock()
{
    std::array<int, D> nn;
    for (int d = 0; d < D; ++d) nn[d] = D == 2 ? 24 : 11;
    return nn;
}

template<int D>
void prepare(termLattice<D>& L)
{
    L.jitter(0.15);
    const Vec<D> c = centre(L);
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        const Vec<D> r = L.ps.x[i] - c;
        L.ps.U[i] = rotation<D>(r);
        L.ps.U[i][0] += 3.0*r[1];
        L.ps.rho[i] = 1000.0*(1 + 0.01*std::sin(40*r[0]) + 0.004*r[1]);
        L.ps.p[i] = 400.0*(L.ps.rho[i] - 1000.0);
        if (L.ps.x[i][1] < 2.5*L.dx) L.ps.type[i] = wallParticle;
    }
    L.g[1] = -9.81;
    L.update();
}


//- The particles stored in cell order (as the solver keeps them in 2D
//  without halos), so that a loop with lanes takes the row path where
//  this CPU runs it
template<int D>
void storeInCellOrder(termLattice<D>& L)
{
    L.ps.permute(L.cells.order());
    L.cells.markSorted();
    L.update();
    EXPECT_TRUE(L.cells.inStorageOrder());
    EXPECT_EQ(rowPathApplies(L.cells, false), D == 2 && rowLanesCpu());
    // (switched off: the gathered lists, for a comparison)
    setRowLanes(false);
    EXPECT_FALSE(rowPathApplies(L.cells, false));
    setRowLanes(true);
}


template<int D>
double maxAbs(const std::vector<Vec<D>>& a)
{
    double m = 0;
    for (const auto& v : a) m = std::max(m, mag(v));
    return m;
}


template<int D>
double maxDiff(const std::vector<Vec<D>>& a, const std::vector<Vec<D>>& b)
{
    double m = 0;
    for (size_t i = 0; i < a.size(); ++i) m = std::max(m, mag(a[i] - b[i]));
    return m;
}


//- The rates of the list with lanes (single: in single precision) and one
//  by one in double; returns the largest differences over the largest
//  rates
template<int D, class... Terms>
std::pair<double, double> lanesAgainstOneByOne
(
    termLattice<D>& L,
    const bool single,
    const Terms&... terms
)
{
    static_assert((true && ... && hasLaneForm<Terms>::value), "lane forms");
    const evaluationState<D> s(L.state());
    std::vector<Vec<D>> a[2];
    std::vector<double> r[2];
    for (int pass = 0; pass < 2; ++pass)
    {
        L.withKernel
        (
            [&](const auto& K)
            {
                if (pass == 0) detail::rateLoop<D>(K, s, L.cells, terms...);
                else detail::rateLoop<D>(K, s, L.cells, terms..., oneByOne<D>());
            },
            single && pass == 0
        );
        a[pass] = L.dUdt();
        r[pass] = L.dRhodt();
    }
    double da = 0, dr = 0, ra = 0;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        da = std::max(da, mag(a[0][i] - a[1][i]));
        dr = std::max(dr, std::abs(r[0][i] - r[1][i]));
        ra = std::max(ra, std::abs(r[1][i]));
    }
    // The gravity is in both: the sums' scale is the rate less it
    Vec<D> g = s.g;
    std::vector<Vec<D>> sums(a[1]);
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        if (L.ps.type[i] == fluidParticle) sums[i] -= g;
    }
    return {da/maxAbs<D>(sums), dr/ra};
}


template<int D>
void gatherAgreement(const double hdx)
{
    termLattice<D> L("wendlandC2", hdx, lanesBlock<D>(), 0.01);
    prepare(L);
    const double R2 = L.R*L.R;
    pairBuffer<D> b0, b1;
    label nBrute = 0, nList = 0;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        label p0 = 0, p1 = 0;
        const label n0 = gatherNeighboursScalar<D>(L.cells, L.ps.x.data(), i, b0, p0);
        ASSERT_EQ(p0 % pairLanes, 0);
        ASSERT_TRUE(p0 >= n0 && p0 < n0 + pairLanes);
        for (label q = n0; q < p0; ++q)
        {
            ASSERT_EQ(b0.j[q], i);
            ASSERT_EQ(b0.r2[q], R2);
        }
        // The brute-force set, same order as the cells'
        std::vector<label> brute;
        L.cells.forCandidates(L.ps.x[i], [&](const label j)
        {
            if (j != i && magSqr(L.ps.x[i] - L.ps.x[j]) < R2) brute.push_back(j);
        });
        ASSERT_EQ(label(brute.size()), n0) << "particle " << i;
        for (label q = 0; q < n0; ++q)
        {
            ASSERT_EQ(b0.j[q], brute[q]);
            ASSERT_EQ(b0.r2[q], magSqr(L.ps.x[i] - L.ps.x[b0.j[q]]));
        }
        nBrute += label(brute.size());
        nList += n0;

        if (!avx512Gather()) continue;
        const label n1 = gatherNeighboursAvx512<D>(L.cells, L.ps.x.data(), i, b1, p1);
        ASSERT_EQ(n1, n0);
        ASSERT_EQ(p1, p0);
        for (label q = 0; q < p0; ++q)
        {
            ASSERT_EQ(b1.j[q], b0.j[q]);
            ASSERT_EQ(b1.r2[q], b0.r2[q]);
            for (int d = 0; d < D; ++d) ASSERT_EQ(b1.rij[d][q], b0.rij[d][q]);
        }
    }
    EXPECT_GT(nList, 10*L.ps.nOwned);
    EXPECT_EQ(nList, nBrute);
    std::cout << "    " << D << "D h/dx " << hdx << ": " << nList
        << " pairs, AVX-512 list " << (avx512Gather() ? "compared" : "not on this CPU")
        << std::endl;
}


//  single: the lanes in single precision (pairPrecision mixed), which agree
//  to the float round-off and differ from double (the float path ran);
//  offset: the lattice moved along x, far from the origin (x_ij formed in
//  double before rounding keeps its resolution, where float positions
//  would not)
//  sorted: the particles stored in cell order (the row path, in 2D on a
//  CPU that runs it)
template<int D>
void termAgreement
(
    const double hdx,
    const bool single = false,
    const double offset = 0,
    const bool sorted = false
)
{
    termLattice<D> L("wendlandC2", hdx, lanesBlock<D>(), 0.01);
    prepare(L);
    if (offset != 0)
    {
        for (label i = 0; i < L.ps.size(); ++i) L.ps.x[i][0] += offset;
        L.cells.build(L.ps.x, L.ps.size(), L.R);
        L.update();
    }
    if (sorted) storeInCellOrder(L);
    else EXPECT_FALSE(rowPathApplies(L.cells, single));
    const evaluationState<D> s(L.state());
    const double tol = single ? 2e-6 : 1e-12;

    modelEntries e;
    e.viscosity = "type artificial; alpha 0.1;";
    e.diffusion = "type fourtakas; delta 0.1;";
    const caseModels m(e);
    const auto& av =
        dynamic_cast<const viscosityModels::artificialViscosity&>(m.viscosity());
    const auto& ft =
        dynamic_cast<const densityDiffusions::fourtakas&>(m.diffusion());

    modelEntries e2;
    e2.viscosity = "type laminar; nu 1e-3; normalise yes;";
    e2.diffusion = "type molteniColagrossi; delta 0.1;";
    const caseModels m2(e2);
    const auto& lv =
        dynamic_cast<const viscosityModels::laminarViscosity&>(m2.viscosity());
    const auto& mc =
        dynamic_cast<const densityDiffusions::molteniColagrossi&>(m2.diffusion());

    const auto d1 = lanesAgainstOneByOne<D>
    (
        L, single, continuityTerm<D, false>(s, false),
        viscosityModels::artificialViscosity::term<D>(av, s),
        densityDiffusions::fourtakas::term<D>(ft, s),
        pressureGradientTerm<D>(s, false, false)
    );
    EXPECT_LT(d1.first, tol) << "artificial viscosity + pressure, dU/dt";
    EXPECT_LT(d1.second, tol) << "continuity + Fourtakas, drho/dt";

    const auto d2 = lanesAgainstOneByOne<D>
    (
        L, single, continuityTerm<D, true>(s, false),
        viscosityModels::laminarViscosity::term<D>(lv, s),
        densityDiffusions::molteniColagrossi::term<D>(mc, s),
        pressureGradientTerm<D>(s, false, false)
    );
    EXPECT_LT(d2.first, tol) << "laminar viscosity (normalised) + pressure";
    EXPECT_LT(d2.second, tol) << "continuity (tensor) + Molteni-Colagrossi";

    // The Monaghan viscosities: Monaghan-Cleary (every pair) and
    // Monaghan-Gingold (approaching pairs, linear and quadratic)
    modelEntries e5;
    e5.viscosity = "type monaghanCleary; nu 1e-3;";
    const caseModels m5(e5);
    const auto d5 = lanesAgainstOneByOne<D>
    (
        L, single, continuityTerm<D, false>(s, false),
        viscosityModels::monaghanClearyViscosity::term<D>
        (
            dynamic_cast<const viscosityModels::monaghanClearyViscosity&>
            (
                m5.viscosity()
            ),
            s
        )
    );
    EXPECT_LT(d5.first, tol) << "Monaghan-Cleary viscosity, dU/dt";
    modelEntries e6;
    e6.viscosity = "type monaghanGingold; alpha 0.1; beta 0.2;";
    const caseModels m6(e6);
    const auto d6 = lanesAgainstOneByOne<D>
    (
        L, single, continuityTerm<D, false>(s, false),
        viscosityModels::monaghanGingold::term<D>
        (
            dynamic_cast<const viscosityModels::monaghanGingold&>
            (
                m6.viscosity()
            ),
            s
        )
    );
    EXPECT_LT(d6.first, tol) << "Monaghan-Gingold viscosity, dU/dt";

    // Antuono: its gradient from its pre-pass (one by one, the same for
    // both loops below)
    modelEntries e3;
    e3.diffusion = "type antuono; delta 0.1;";
    const caseModels m3(e3);
    const auto& an =
        dynamic_cast<const densityDiffusions::antuono&>(m3.diffusion());
    L.withKernel([&](const auto& K)
    {
        const densityDiffusions::antuono::prePassTerm<D> pre(an, s);
        fusedLoop<D>
        (
            L.cells, s.ps.x, s.V(), s.ps.nOwned, s.ps.ranges, K,
            [&](const label i) { return pre.selects(i); }, everyParticle(),
            [](const label, particleRates<D>&) {}, noStore(),
            [](const label) {}, pre, oneByOne<D>()
        );
    });
    const auto d3 = lanesAgainstOneByOne<D>
    (
        L, single, continuityTerm<D, false>(s, false),
        densityDiffusions::antuono::term<D>(an, s)
    );
    EXPECT_LT(d3.second, tol) << "continuity + Antuono, drho/dt";

    // Kernel correction of continuity and momentum with TIC: the
    // renormalisation matrix in lanes, read by the terms' finish().  The
    // velocity above is free of divergence, which the corrected continuity
    // gives exactly (drho/dt at round-off): an expansion makes its rates
    // a scale to compare with
    const Vec<D> c = centre(L);
    for (label i = 0; i < L.ps.nOwned; ++i) L.ps.U[i] += 0.5*(L.ps.x[i] - c);
    L.update();
    const auto d4 = lanesAgainstOneByOne<D>
    (
        L, single, renormalisationTerm<D>(s, true), kernelSumsTerm<D>(s, 1.0),
        continuityTerm<D, true>(s, true),
        viscosityModels::artificialViscosity::term<D>(av, s),
        pressureGradientTerm<D>(s, true, true)
    );
    EXPECT_LT(d4.first, tol) << "corrected pressure gradient with TIC";
    EXPECT_LT(d4.second, tol) << "corrected continuity";

    if (single)
    {
        // (the double lanes agree to 1e-15)
        EXPECT_GT(d1.first, 1e-12) << "dU/dt not in single precision";
        EXPECT_GT(d1.second, 1e-12) << "drho/dt not in single precision";
        EXPECT_GT(d4.first, 1e-12) << "dU/dt not in single precision";
        EXPECT_GT(d4.second, 1e-12) << "drho/dt not in single precision";
    }
    std::cout << "    " << D << "D h/dx " << hdx
        << (single ? ", single precision" : "")
        << (offset != 0 ? ", far from the origin" : "")
        << (sorted && rowPathApplies(L.cells, single) ? ", row path" : "")
        << ": lanes against one by one "
        << d1.first << " " << d1.second << " " << d2.first << " " << d2.second
        << " " << d3.second << " " << d4.first << " " << d4.second
        << " (relative)" << std::endl;
}

//- The kernel sums and the delta-plus shifting sums (fields written by
//  their finish()) with lanes and one by one
template<int D>
void shiftingSumsAgreement(const double hdx, const bool sorted = false)
{
    termLattice<D> L("wendlandC2", hdx, lanesBlock<D>(), 0.01);
    prepare(L);
    if (sorted) storeInCellOrder(L);
    const evaluationState<D> s(L.state());
    modelEntries e;
    e.shifting = "type deltaPlus; closePairRadius 0.8;";
    const caseModels m(e);
    const auto& dp =
        dynamic_cast<const shiftingModels::deltaPlusShifting&>(m.shifting());

    std::vector<double> Gamma[2];
    std::vector<Vec<D>> grad[2], shift[2], close[2];
    for (int pass = 0; pass < 2; ++pass)
    {
        L.withKernel([&](const auto& K)
        {
            const kernelSumsTerm<D> sums(s, K.W0());
            const shiftingModels::deltaPlusShifting::term<D> shifting(dp, s, K);
            static_assert(hasLaneForm<decltype(shifting)>::value, "");
            if (pass == 0) detail::rateLoop<D>(K, s, L.cells, sums, shifting);
            else detail::rateLoop<D>(K, s, L.cells, sums, shifting, oneByOne<D>());
        });
        Gamma[pass] = L.ps.scalarField("Gamma");
        grad[pass] = L.ps.vectorField("gradGamma");
        shift[pass] = L.ps.vectorField("shiftGradient");
        close[pass] = L.ps.vectorField("shiftCloseGradient");
    }
    double dG = 0, dg = 0, ds = 0, dc = 0;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        dG = std::max(dG, std::abs(Gamma[0][i] - Gamma[1][i]));
        dg = std::max(dg, mag(grad[0][i] - grad[1][i]));
        ds = std::max(ds, mag(shift[0][i] - shift[1][i]));
        dc = std::max(dc, mag(close[0][i] - close[1][i]));
    }
    dg /= maxAbs<D>(grad[1]);
    ds /= maxAbs<D>(shift[1]);
    dc /= std::max(maxAbs<D>(close[1]), 1e-300);
    EXPECT_GT(maxAbs<D>(close[1]), 0.0) << "close pairs exercised";
    EXPECT_LT(dG, 1e-13) << "Gamma";
    EXPECT_LT(dg, 1e-12) << "grad Gamma";
    EXPECT_LT(ds, 1e-12) << "delta-plus shift gradient";
    EXPECT_LT(dc, 1e-12) << "close-pair gradient";
    std::cout << "    " << D << "D h/dx " << hdx << ": Gamma " << dG
        << ", grad Gamma " << dg << ", shift " << ds << ", close " << dc
        << std::endl;

    // Transport velocity's background-pressure sum and the gradients of
    // the consistent shift (shiftCorrectionTerm)
    modelEntries e2;
    e2.shifting = "type transportVelocity;";
    const caseModels m2(e2);
    const auto& tv =
        dynamic_cast<const shiftingModels::transportVelocityShifting&>
        (
            m2.shifting()
        );
    std::vector<Vec<D>> tvShift[2], gradRho[2], gradU[2][D];
    for (int pass = 0; pass < 2; ++pass)
    {
        L.withKernel([&](const auto& K)
        {
            const kernelSumsTerm<D> sums(s, K.W0());
            const shiftingModels::transportVelocityShifting::term<D> shifting
            (
                tv, s, K
            );
            const shiftCorrectionTerm<D> correction(tv, s, K);
            static_assert(hasLaneForm<decltype(shifting)>::value, "");
            static_assert(hasLaneForm<decltype(correction)>::value, "");
            if (pass == 0)
            {
                detail::rateLoop<D>(K, s, L.cells, sums, shifting, correction);
            }
            else
            {
                detail::rateLoop<D>
                (
                    K, s, L.cells, sums, shifting, correction, oneByOne<D>()
                );
            }
        });
        tvShift[pass] = L.ps.vectorField("shiftGradient");
        gradRho[pass] = L.ps.vectorField("shiftGradRho");
        for (int k = 0; k < D; ++k)
        {
            gradU[pass][k] = L.ps.vectorField(shiftGradUName(k));
        }
    }
    const double dt = maxDiff(tvShift[0], tvShift[1])/maxAbs<D>(tvShift[1]);
    const double dr = maxDiff(gradRho[0], gradRho[1])/maxAbs<D>(gradRho[1]);
    double du = 0;
    for (int k = 0; k < D; ++k)
    {
        EXPECT_GT(maxAbs<D>(gradU[1][k]), 0.0);
        du = std::max(du, maxDiff(gradU[0][k], gradU[1][k])/maxAbs<D>(gradU[1][k]));
    }
    EXPECT_GT(maxAbs<D>(tvShift[1]), 0.0);
    EXPECT_GT(maxAbs<D>(gradRho[1]), 0.0);
    EXPECT_LT(dt, 1e-12) << "transport-velocity shift gradient";
    EXPECT_LT(dr, 1e-12) << "consistent shift: grad rho";
    EXPECT_LT(du, 1e-12) << "consistent shift: grad u";
    std::cout << "    " << D << "D h/dx " << hdx << ": transport velocity "
        << dt << ", grad rho " << dr << ", grad u " << du << std::endl;
}

//- A pre-pass term over the particles it selects, with lanes (pass 0) and
//  one by one (pass 1)
template<int D, class Term>
void prePass(termLattice<D>& L, const Term& term, const int pass)
{
    static_assert(hasLaneForm<Term>::value, "lane form");
    const evaluationState<D> s(L.state());
    L.withKernel([&](const auto& K)
    {
        auto select = [&](const label i) { return term.selects(i); };
        auto none = [](const label, particleRates<D>&) {};
        auto skip = [](const label) {};
        if (pass == 0)
        {
            fusedLoop<D>
            (
                L.cells, s.ps.x, s.V(), s.ps.nOwned, s.ps.ranges, K, select,
                everyParticle(), none, noStore(), skip, term
            );
        }
        else
        {
            fusedLoop<D>
            (
                L.cells, s.ps.x, s.V(), s.ps.nOwned, s.ps.ranges, K, select,
                everyParticle(), none, noStore(), skip, term, oneByOne<D>()
            );
        }
    });
}


template<int D>
void prePassAgreement(const double hdx, const bool sorted = false)
{
    termLattice<D> L("wendlandC2", hdx, lanesBlock<D>(), 0.01);
    prepare(L);
    if (sorted) storeInCellOrder(L);
    const double tol = 1e-12;

    // Antuono's renormalised density gradient
    modelEntries e;
    e.diffusion = "type antuono; delta 0.1;";
    const caseModels m(e);
    const auto& an =
        dynamic_cast<const densityDiffusions::antuono&>(m.diffusion());
    std::vector<Vec<D>> grad[2];
    for (int pass = 0; pass < 2; ++pass)
    {
        const evaluationState<D> s(L.state());
        const densityDiffusions::antuono::prePassTerm<D> pre(an, s);
        prePass(L, pre, pass);
        grad[pass] = L.ps.vectorField("gradRho");
    }
    const double d = maxDiff(grad[0], grad[1])/maxAbs<D>(grad[1]);
    EXPECT_GT(maxAbs<D>(grad[1]), 0.0);
    EXPECT_LT(d, tol) << "Antuono gradient";
    std::cout << "    " << D << "D h/dx " << hdx << ": Antuono gradient " << d
        << " (relative)" << std::endl;

    // The density by summation
    std::vector<double> rhoSum[2];
    for (int pass = 0; pass < 2; ++pass)
    {
        const evaluationState<D> s(L.state());
        L.withKernel([&](const auto& K)
        {
            const densitySummationTerm<D> sum(s, K.W0());
            prePass(L, sum, pass);
        });
        rhoSum[pass] = L.ps.scalarField("rhoSum");
    }
    double ds = 0;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        if (L.ps.type[i] != fluidParticle) continue;
        EXPECT_GT(rhoSum[1][i], 0.0);
        ds = std::max(ds, std::abs(rhoSum[0][i] - rhoSum[1][i])/rhoSum[1][i]);
    }
    EXPECT_LT(ds, 1e-14) << "density summation";
    std::cout << "    " << D << "D h/dx " << hdx << ": density summation "
        << ds << " (relative)" << std::endl;
}

} // End anonymous namespace


TEST(pairLanes, gatherImplementationsAgree2D) { gatherAgreement<2>(1.414); gatherAgreement<2>(3); }
TEST(pairLanes, gatherImplementationsAgree3D) { gatherAgreement<3>(1.414); gatherAgreement<3>(2); }
TEST(pairLanes, lanesMatchOneByOne2D) { termAgreement<2>(1.414); termAgreement<2>(3); }
TEST(pairLanes, lanesMatchOneByOne3D) { termAgreement<3>(1.414); termAgreement<3>(2); }
TEST(pairLanes, rowPathMatchesOneByOne2D)
{
    // (the one-by-one loop gathers a list; the lanes take the row path)
    termAgreement<2>(1.414, false, 0, true);
    termAgreement<2>(3, false, 0, true);
    termAgreement<2>(1.414, false, 1e4, true);
    shiftingSumsAgreement<2>(1.414, true);
    shiftingSumsAgreement<2>(3, true);
    prePassAgreement<2>(1.414, true);
    prePassAgreement<2>(3, true);
}
TEST(pairLanes, singlePrecisionMatchesDouble2D)
{
    termAgreement<2>(1.414, true);
    termAgreement<2>(3, true);
    termAgreement<2>(1.414, true, 1e4);
}
TEST(pairLanes, singlePrecisionMatchesDouble3D)
{
    termAgreement<3>(2, true);
    termAgreement<3>(2, true, 1e4);
}
TEST(pairLanes, shiftingSumsMatchOneByOne2D) { shiftingSumsAgreement<2>(1.414); shiftingSumsAgreement<2>(3); }
TEST(pairLanes, shiftingSumsMatchOneByOne3D) { shiftingSumsAgreement<3>(2); }
TEST(pairLanes, prePassMatchesOneByOne2D) { prePassAgreement<2>(1.414); prePassAgreement<2>(3); }
TEST(pairLanes, prePassMatchesOneByOne3D) { prePassAgreement<3>(2); }

// ************************************************************************* //
