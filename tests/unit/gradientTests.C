/*---------------------------------------------------------------------------*\
Description
    Gradient of a linear field f = a.x + b on a regular lattice block with
    free faces on every side (so with edges and corners):
      - difference-form gradient sum_j (f_j - f_i) grad_i W_ij V_j: in the
        interior it is M a, M = -sum_j F_ij x_ij x_ij^T V_j the lattice
        moment (latticeSums), within 1e-10 |a|; M = I up to the kernel's
        lattice-sum error, so the gradient is a within 1e-3 |a| (or the
        kernel's stated bound at small h/dx, latticeTolerance): exact only
        up to that lattice error, not to round-off;
        wrong near the free surface: error > 1e-2 |a| for every particle of
        the outermost layer (faces, edges, corners);
      - renormalised gradient L_i sum_j (f_j - f_i) grad_i W_ij V_j: exact
        within 1e-10 |a| at every particle, surface, edge and corner
        particles included.

\*---------------------------------------------------------------------------*/

#include "sphTestHelpers.H"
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

template<>
std::array<int, 2> blockSize<2>() { return {{22, 20}}; }

template<>
std::array<int, 3> blockSize<3>() { return {{15, 14, 16}}; }


template<int D>
void checkLinearGradient(const std::string& name, const double hdx)
{
    const double dx = 0.01;
    latticeBlock<D> L(name, hdx, blockSize<D>(), dx);
    const latticeSums<D> S(L.kern(), L.h, dx);
    const latticeTolerance tol(name, hdx);
    const auto ops = L.ops();

    Vec<D> a;
    const double ac[3] = {0.7, -1.3, 0.4};
    for (int d = 0; d < D; ++d) a[d] = ac[d];
    const double b = 2.5;
    const double magA = mag(a);
    Eigen::Matrix<double, D, 1> ae;
    for (int d = 0; d < D; ++d) ae(d) = a[d];
    const Eigen::Matrix<double, D, 1> Ma = S.M*ae;
    Vec<D> gLattice;
    for (int d = 0; d < D; ++d) gLattice[d] = Ma(d);

    const std::vector<double> f =
        L.scalarField([&](const Vec<D>& x) { return dot(a, x) + b; });
    const std::vector<Vec<D>> g = ops.gradient(f);
    const std::vector<Vec<D>> gL = ops.renormalisedGradient(f);

    double maxInterior = 0, minOuter = HUGE_VAL, maxRenorm = 0;
    label nInterior = 0, nOuter = 0;
    limitedChecks lim;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        lim([&]
        {
            const double err = mag(g[i] - a)/magA;
            const double errL = mag(gL[i] - a)/magA;
            maxRenorm = std::max(maxRenorm, errL);
            EXPECT_LT(errL, 1e-10)
                << name << " " << D << "D h/dx " << hdx
                << " renormalised gradient at face distance/dx "
                << L.faceDistance(i)/dx;

            if (L.fullSupport(i))
            {
                ++nInterior;
                maxInterior = std::max(maxInterior, err);
                EXPECT_LT(mag(g[i] - gLattice)/magA, 1e-10 + S.ambM)
                    << name << " " << D << "D h/dx " << hdx
                    << " difference-form gradient against the lattice value M a";
            }
            else if (L.faceDistance(i) < dx)
            {
                // outermost layer
                ++nOuter;
                minOuter = std::min(minOuter, err);
                EXPECT_GT(err, 1e-2)
                    << name << " " << D << "D h/dx " << hdx
                    << " difference-form gradient at the surface, x = ("
                    << L.ps.x[i][0] << ", " << L.ps.x[i][1] << ")";
            }
        });
    }
    ASSERT_GT(nInterior, 0);
    ASSERT_GT(nOuter, 0);
    EXPECT_LT(maxInterior, tol.moment)
        << name << " " << D << "D h/dx " << hdx
        << " difference-form gradient, interior";

    std::printf
    (
        "    [%s %dD h/dx %.1f] linear f: interior |err|/|a| %.2e,"
        " surface min %.2e, renormalised max %.2e\n",
        name.c_str(), D, hdx, maxInterior, minOuter, maxRenorm
    );
}


class linearGradient2D : public ::testing::TestWithParam<kernelHdx> {};
class linearGradient3D : public ::testing::TestWithParam<kernelHdx> {};

} // End anonymous namespace


TEST_P(linearGradient2D, exactInteriorRenormalisedEverywhere)
{
    checkLinearGradient<2>(std::get<0>(GetParam()), std::get<1>(GetParam()));
}

TEST_P(linearGradient3D, exactInteriorRenormalisedEverywhere)
{
    checkLinearGradient<3>(std::get<0>(GetParam()), std::get<1>(GetParam()));
}


INSTANTIATE_TEST_SUITE_P
(
    allKernels,
    linearGradient2D,
    allKernelsBothHdx(),
    paramName
);

INSTANTIATE_TEST_SUITE_P
(
    allKernels,
    linearGradient3D,
    allKernelsBothHdx(),
    paramName
);
