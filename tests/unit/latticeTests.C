/*---------------------------------------------------------------------------*\
Description
    Lattice sums on a regular square (2D) / cubic (3D) lattice, every kernel,
    h/dx = 1.3 and 2.0.

    latticeSums: the infinite-lattice sums Gamma = sum W V and
    M = -sum F x x^T V (which is I for the continuous kernel) meet the
    latticeTolerance table (1e-3, or the kernel's stated bound at small
    h/dx); the table of their errors is printed.

    On a slab (periodic along x, and z in 3D, free surfaces at y = 0 and
    y = Ly, void beyond):
      - interior (whole support inside the lattice): Gamma equals the
        reference lattice sum within 1e-12 and 1 within the table's bound
        (1e-3 where the kernel allows); grad Gamma = 0 (|grad Gamma| h <
        1e-10);
      - particles within the support of a free surface: Gamma below the
        interior value, growing monotonically inwards, below 0.9 in the
        outermost layer and below 1 everywhere near the surface (where
        the lattice sum exceeds 1 + 1e-3, i.e. wendlandC2/C4 at h/dx 1.3,
        the layers that miss less than that excess are above 1);
        grad Gamma normal to the face (tangential part < 1e-10/h) and
        pointing into the fluid, grad Gamma . n_out < 0 (Gamma grows from
        the surface inwards: -grad Gamma is the outward normal estimate);
      - Morris Laplacian of f = |x - c|^2: equals the lattice value 2 tr M
        within 1e-8, and 2D within 1e-2 (or 4 D |M - I| bound where the
        lattice error is larger);
      - divergence of u = A x + b: equals tr(A M) within 1e-10 |A|, and
        tr A within the table's moment bound times |A|.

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


//- Slab of the lattice: periodic in every direction but y (d = 1)
template<int D>
std::array<int, D> slabSize();

template<>
std::array<int, 2> slabSize<2>() { return {{16, 22}}; }

template<>
std::array<int, 3> slabSize<3>() { return {{14, 18, 14}}; }

template<int D>
std::array<bool, D> slabPeriodic()
{
    std::array<bool, D> p;
    for (int d = 0; d < D; ++d) p[d] = (d != 1);
    return p;
}


template<int D>
void checkLatticeSums(const std::string& name, const double hdx)
{
    const double dx = 0.01;
    autoPtr<kernel> k = makeKernel(name, D, hdx);
    const latticeSums<D> S(k(), hdx*dx, dx);
    const latticeTolerance tol(name, hdx);

    std::printf
    (
        "    lattice sums %-13s %dD h/dx %.1f: Gamma - 1 = %+.2e (tol %.1e),"
        " |M - I| = %.2e (tol %.1e)\n",
        name.c_str(), D, hdx, S.Gamma - 1, tol.gamma, S.momentNorm(),
        tol.moment
    );
    EXPECT_NEAR(S.Gamma, 1.0, tol.gamma) << name << " " << D << "D " << hdx;
    EXPECT_LE(S.momentNorm(), tol.moment) << name << " " << D << "D " << hdx;
}


template<int D>
void checkGamma(const std::string& name, const double hdx)
{
    const double dx = 0.01;
    latticeBlock<D> L(name, hdx, slabSize<D>(), dx, slabPeriodic<D>());
    const latticeSums<D> S(L.kern(), L.h, dx);
    const latticeTolerance tol(name, hdx);
    const auto ops = L.ops();
    const std::vector<double> G = ops.Gamma();
    const std::vector<Vec<D>> gG = ops.gradGamma();

    // Interior
    limitedChecks lim;
    label nInterior = 0;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        if (!L.fullSupport(i)) continue;
        ++nInterior;
        lim([&]
        {
            EXPECT_NEAR(G[i], S.Gamma, 1e-12 + S.ambW)
                << name << " " << D << "D h/dx " << hdx
                << " interior Gamma against the lattice sum, y = "
                << L.ps.x[i][1];
            EXPECT_NEAR(G[i], 1.0, tol.gamma)
                << name << " " << D << "D h/dx " << hdx << " interior Gamma, y = "
                << L.ps.x[i][1];
            EXPECT_LT(mag(gG[i])*L.h, 1e-10 + S.ambG*L.h)
                << name << " " << D << "D h/dx " << hdx << " interior grad Gamma";
        });
    }
    ASSERT_GT(nInterior, 0);

    // Near the two free faces
    limitedChecks limSurface;
    label nSurface = 0;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        if (L.fullSupport(i)) continue;
        ++nSurface;
        limSurface([&]
        {
            const double y = L.ps.x[i][1];
            const bool top = (y > 0.5*L.length(1));
            const double nOut = top ? 1.0 : -1.0;
            const double depth = top ? L.distHi(i, 1) : L.distLo(i, 1);
            const std::string where =
                name + " " + std::to_string(D) + "D h/dx "
              + std::to_string(hdx) + ", depth/dx = "
              + std::to_string(depth/dx) + ": ";

            // Below 1: where the lattice sum itself exceeds 1 by more than
            // 1e-3 (wendlandC2/C4 at h/dx 1.3: 1.01) only the outermost layer,
            // which misses half its support
            if (S.Gamma < 1 + 1e-3 || depth < dx)
            {
                EXPECT_LT(G[i], 1.0) << where << "Gamma near the surface";
            }
            if (depth < dx)
            {
                EXPECT_LT(G[i], 0.9) << where << "Gamma at the surface";
            }
            EXPECT_LT(G[i], S.Gamma - S.ambW) << where << "Gamma near the surface";

            // Gamma decreases towards the surface: the particle one layer
            // nearer the surface (same column) has a smaller Gamma
            Vec<D> xo = L.ps.x[i];
            xo[1] += nOut*dx;
            if (xo[1] > 0 && xo[1] < L.length(1))
            {
                label o = -1;
                for (label j = 0; j < L.ps.nOwned; ++j)
                {
                    if (magSqr(L.ps.x[j] - xo) < 1e-6*dx*dx) { o = j; break; }
                }
                ASSERT_GE(o, 0);
                EXPECT_LT(G[o], G[i]) << where << "Gamma not decreasing outwards";
            }

            // grad Gamma: along the normal, into the fluid
            EXPECT_LT(gG[i][1]*nOut, 0.0) << where << "grad Gamma . n_out";
            for (int d = 0; d < D; ++d)
            {
                if (d == 1) continue;
                EXPECT_LT(std::abs(gG[i][d])*L.h, 1e-10 + S.ambG*L.h)
                    << where << "tangential grad Gamma";
            }
        });
    }
    ASSERT_GT(nSurface, 0);
}


template<int D>
void checkLaplacianDivergence(const std::string& name, const double hdx)
{
    const double dx = 0.01;
    latticeBlock<D> L(name, hdx, slabSize<D>(), dx, slabPeriodic<D>());
    const latticeSums<D> S(L.kern(), L.h, dx);
    const latticeTolerance tol(name, hdx);
    const auto ops = L.ops();

    // f = |x - c|^2, lap f = 2D; on the lattice 2 tr M
    Vec<D> c;
    for (int d = 0; d < D; ++d) c[d] = 0.3*L.length(d) + 0.0123;
    const std::vector<double> f =
        L.scalarField([&](const Vec<D>& x) { return magSqr(x - c); });
    const std::vector<double> lap = ops.laplacian(f);
    const double lapLattice = 2*S.M.trace();
    const double tolLap = std::max(1e-2, 4*D*tol.moment);

    // u = A x + b, div u = tr A; on the lattice tr(A M)
    Eigen::Matrix<double, D, D> A;
    const double Ac[3][3] = {{0.3, -1.1, 0.5}, {0.7, 0.9, -0.2}, {-0.4, 0.6, -1.7}};
    for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) A(a, b) = Ac[a][b];
    const double magA = A.norm();
    const double divLattice = (A*S.M).trace();
    const std::vector<Vec<D>> u = L.vectorField
    (
        [&](const Vec<D>& x)
        {
            Vec<D> v;
            for (int a = 0; a < D; ++a)
            {
                v[a] = 0.25*(a + 1);
                for (int b = 0; b < D; ++b) v[a] += A(a, b)*x[b];
            }
            return v;
        }
    );
    const std::vector<double> div = ops.divergence(u);

    limitedChecks lim;
    label nInterior = 0;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        if (!L.fullSupport(i)) continue;
        ++nInterior;
        lim([&]
        {
            const double ambLap = 2*S.ambM + 4*mag(L.ps.x[i] - c)*S.ambG;
            EXPECT_NEAR(lap[i], lapLattice, 1e-8 + ambLap)
                << name << " " << D << "D h/dx " << hdx
                << " Laplacian of |x|^2 against the lattice value";
            EXPECT_NEAR(lap[i], 2.0*D, tolLap)
                << name << " " << D << "D h/dx " << hdx << " Laplacian of |x|^2";
            EXPECT_NEAR(div[i], divLattice, (1e-10 + S.ambM)*magA)
                << name << " " << D << "D h/dx " << hdx
                << " div(A x + b) against the lattice value";
            EXPECT_NEAR(div[i], A.trace(), tol.moment*magA)
                << name << " " << D << "D h/dx " << hdx << " div(A x + b)";
        });
    }
    ASSERT_GT(nInterior, 0);
}


class lattice2D : public ::testing::TestWithParam<kernelHdx> {};
class lattice3D : public ::testing::TestWithParam<kernelHdx> {};

} // End anonymous namespace


TEST_P(lattice2D, latticeSums)
{
    checkLatticeSums<2>(std::get<0>(GetParam()), std::get<1>(GetParam()));
}

TEST_P(lattice3D, latticeSums)
{
    checkLatticeSums<3>(std::get<0>(GetParam()), std::get<1>(GetParam()));
}

TEST_P(lattice2D, GammaAndFreeSurface)
{
    checkGamma<2>(std::get<0>(GetParam()), std::get<1>(GetParam()));
}

TEST_P(lattice3D, GammaAndFreeSurface)
{
    checkGamma<3>(std::get<0>(GetParam()), std::get<1>(GetParam()));
}

TEST_P(lattice2D, LaplacianAndDivergence)
{
    checkLaplacianDivergence<2>(std::get<0>(GetParam()), std::get<1>(GetParam()));
}

TEST_P(lattice3D, LaplacianAndDivergence)
{
    checkLaplacianDivergence<3>(std::get<0>(GetParam()), std::get<1>(GetParam()));
}


INSTANTIATE_TEST_SUITE_P
(
    allKernels,
    lattice2D,
    allKernelsBothHdx(),
    paramName
);

INSTANTIATE_TEST_SUITE_P
(
    allKernels,
    lattice3D,
    allKernelsBothHdx(),
    paramName
);
