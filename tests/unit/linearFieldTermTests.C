/*---------------------------------------------------------------------------*\
Description
    The pressure and continuity terms (pressureGradientTerm, continuityTerm,
    with and without the kernel correction, renormalisationTerm before them)
    in the solver's rate loop (evaluatePasses, every other model off, g = 0)
    for linear fields p = a.x + b and u = A x + c on a lattice block with
    free faces on every side (edges and corners), every kernel, h/dx 1.3
    and 2.0, 2D and 3D.  rho = rho0, so dUdt = -grad p/rho0 and dRhodt =
    -rho0 div u for exact terms.  M = -sum F x x^T V is the lattice moment
    (latticeSums), I for the continuous kernel:
      - without the correction, interior (whole support inside): dUdt =
        -M a/rho0 within (1e-10 + amb) |a|/rho0 (the symmetric (p_i + p_j)
        form adds 2 p_i grad Gamma_i = 0 there), so -a/rho0 only to the
        lattice error (latticeTolerance moment bound); dRhodt = -rho0
        tr(A M) within (1e-10 + amb) |A| rho0;
        outermost layer: the pressure term is wrong by more than 1e-2 |a|
        at every particle (2 p_i grad Gamma_i of the truncated support),
        the divergence by more than 1e-2 |A| somewhere (at some edge and
        corner particles the truncations along several directions
        compensate: 2e-3 |A| measured);
      - with the correction (kernelCorrection { continuity yes; momentum
        yes; }): interior dUdt = -a/rho0 within 1e-10 |a|/rho0 (plus the
        gaussian's amb.) and dRhodt = -rho0 tr A within 1e-10 |A| rho0;
        the divergence is exact (1e-10) wherever L_i is formed.
    amb: the change that lattice sites at exactly r = R (to rounding) can
    make (the truncated gaussian's dW/dr jumps at R; zero otherwise).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "pairTermTestHelpers.H"
#include <tuple>

using namespace sphTest;

namespace
{

typedef std::tuple<std::string, double> kernelHdx;

std::string paramName(const ::testing::TestParamInfo<kernelHdx>& info)
{
    return std::get<0>(info.param) + "_" + hdxLabel(std::get<1>(info.param));
}

template<int D>
std::array<int, D> blockSize();
template<> std::array<int, 2> blockSize<2>() { return {{22, 20}}; }
template<> std::array<int, 3> blockSize<3>() { return {{15, 14, 16}}; }


template<int D>
void checkLinearFields(const std::string& name, const double hdx)
{
    typedef Eigen::Matrix<double, D, 1> evec;
    typedef Eigen::Matrix<double, D, D> emat;
    const double dx = 0.01;
    const double rho0 = 1000;
    termLattice<D> L(name, hdx, blockSize<D>(), dx, std::array<bool, D>{}, rho0);
    const latticeSums<D> S(L.kern(), L.h, dx);
    const latticeTolerance tol(name, hdx);

    // p = a.x + b
    Vec<D> a;
    evec ae;
    const double ac[3] = {0.7, -1.3, 0.4};
    for (int d = 0; d < D; ++d) ae(d) = a[d] = ac[d];
    const double b = 2.5;
    const double magA = mag(a);
    const evec Ma = S.M*ae;

    // u = A x + c
    emat A;
    const double Ac[3][3] = {{0.3, -1.1, 0.5}, {0.7, 0.9, -0.2}, {-0.4, 0.6, -1.7}};
    for (int r = 0; r < D; ++r)
        for (int s = 0; s < D; ++s) A(r, s) = Ac[r][s];
    const double normA = A.norm();
    const double divLattice = (A*S.M).trace();

    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        const Vec<D>& x = L.ps.x[i];
        L.ps.p[i] = dot(a, x) + b;
        for (int r = 0; r < D; ++r)
        {
            L.ps.U[i][r] = 0.25*(r + 1);
            for (int s = 0; s < D; ++s) L.ps.U[i][r] += A(r, s)*x[s];
        }
    }

    // Without the correction
    const caseModels plain;
    L.passes(plain);
    const std::vector<Vec<D>> a0(L.dUdt());
    const std::vector<double> r0(L.dRhodt());

    // With it
    modelEntries e;
    e.kgcContinuity = true;
    e.kgcMomentum = true;
    const caseModels corrected(e);
    L.passes(corrected);
    const std::vector<Vec<D>> a1(L.dUdt());
    const std::vector<double> r1(L.dRhodt());

    // Where L_i is formed (the loop's own test), to check the divergence
    // there
    std::vector<int> nearS(L.ps.size()), formed(L.ps.size());
    std::vector<double> lambda(L.ps.size());
    {
        evaluationState<D> s(L.state());
        L.withKernel([&](const auto& K)
        {
            detail::rateLoop<D>
            (
                K, s, L.cells, renormalisationTerm<D>(s, true),
                renormalisationProbe<D>{nearS.data(), lambda.data(), formed.data()}
            );
        });
    }

    const std::string what =
        name + " " + std::to_string(D) + "D h/dx " + std::to_string(hdx);
    double maxInt = 0, minOuterP = HUGE_VAL, maxOuterDiv = 0;
    double maxCorrP = 0, maxCorrDiv = 0;
    label nInterior = 0, nOuter = 0, nFormed = 0;
    limitedChecks lim;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        lim([&]
        {
            const double pi = std::abs(L.ps.p[i]);
            Vec<D> gradP0, gradP1;
            for (int d = 0; d < D; ++d)
            {
                gradP0[d] = -rho0*a0[i][d];
                gradP1[d] = -rho0*a1[i][d];
            }
            const double div0 = -r0[i]/rho0;
            const double div1 = -r1[i]/rho0;
            if (formed[i])
            {
                ++nFormed;
                maxCorrDiv = std::max(maxCorrDiv, std::abs(div1 - A.trace())/normA);
                EXPECT_NEAR(div1, A.trace(), 1e-10*normA)
                    << what << " corrected divergence where L is formed,"
                    << " face distance/dx " << L.faceDistance(i)/dx;
            }
            if (L.fullSupport(i))
            {
                ++nInterior;
                Vec<D> gl;
                for (int d = 0; d < D; ++d) gl[d] = Ma(d);
                maxInt = std::max(maxInt, mag(gradP0 - a)/magA);
                EXPECT_LT(mag(gradP0 - gl)/magA, 1e-10 + S.ambM + 2*pi*S.ambG/magA)
                    << what << " pressure term against the lattice value M a";
                EXPECT_NEAR(div0, divLattice, (1e-10 + S.ambM)*normA)
                    << what << " divergence against the lattice value tr(A M)";
                EXPECT_LT(mag(gradP0 - a)/magA, tol.moment + S.ambM + 2*pi*S.ambG/magA)
                    << what << " pressure term, interior (lattice moment bound)";
                maxCorrP = std::max(maxCorrP, mag(gradP1 - a)/magA);
                EXPECT_LT(mag(gradP1 - a)/magA, 1e-10 + 4*pi*S.ambG/magA)
                    << what << " corrected pressure term, interior";
                EXPECT_TRUE(formed[i]) << what << " L not formed in the interior";
            }
            else if (L.faceDistance(i) < dx)
            {
                ++nOuter;
                minOuterP = std::min(minOuterP, mag(gradP0 - a)/magA);
                maxOuterDiv = std::max(maxOuterDiv, std::abs(div0 - A.trace())/normA);
                EXPECT_GT(mag(gradP0 - a)/magA, 1e-2)
                    << what << " pressure term at the surface";
            }
        });
    }
    ASSERT_GT(nInterior, 0);
    ASSERT_GT(nOuter, 0);
    EXPECT_GT(maxOuterDiv, 1e-2)
        << what << " divergence in the outermost layer without the correction:"
        << " wrong by more than 1e-2 |A| somewhere";
    std::printf
    (
        "    [%s] interior |grad p err|/|a| %.2e (corrected %.2e); outermost"
        " layer: pressure min %.2e, divergence max %.2e; corrected divergence"
        " max %.2e over %ld/%ld particles with L\n",
        what.c_str(), maxInt, maxCorrP, minOuterP, maxOuterDiv, maxCorrDiv,
        long(nFormed), long(L.ps.nOwned)
    );
}


class linearFields2D : public ::testing::TestWithParam<kernelHdx> {};
class linearFields3D : public ::testing::TestWithParam<kernelHdx> {};

} // End anonymous namespace


TEST_P(linearFields2D, pressureAndContinuity)
{
    checkLinearFields<2>(std::get<0>(GetParam()), std::get<1>(GetParam()));
}

TEST_P(linearFields3D, pressureAndContinuity)
{
    checkLinearFields<3>(std::get<0>(GetParam()), std::get<1>(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(allKernels, linearFields2D, allKernelsBothHdx(), paramName);
INSTANTIATE_TEST_SUITE_P(allKernels, linearFields3D, allKernelsBothHdx(), paramName);


// ************************************************************************* //
