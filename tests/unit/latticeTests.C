/*---------------------------------------------------------------------------*\
Description
    Lattice sums on a regular square (2D) / cubic (3D) lattice, every kernel,
    h/dx = 1.3 and 2.0.

    latticeSums: the infinite-lattice sums Gamma = sum W V and
    M = -sum F x x^T V (which is I for the continuous kernel) meet the
    latticeTolerance table (1e-3, or the kernel's stated bound at small
    h/dx); the table of their errors is printed.

    kernelSumsTerm and pressureGradientTerm in the solver's rate loop
    (evaluatePasses; shifting { type fickian; } puts the kernel sums in the
    list, every other model off, g = 0) on a slab (periodic along x, and z
    in 3D, free surfaces at y = 0 and y = Ly, void beyond), uniform
    pressure p0, rho = rho0:
      - interior (whole support inside the lattice): Gamma equals the
        reference lattice sum within 1e-12 and 1 within the table's bound
        (1e-3 where the kernel allows); grad Gamma = 0 (|grad Gamma| h <
        1e-10); the pressure term of the uniform pressure is zero,
        |dUdt| rho0 h/p0 < 1e-10;
      - particles within the support of a free surface: Gamma below the
        interior value, growing monotonically inwards, below 0.9 in the
        outermost layer (and above 0.5) and below 1 everywhere near the
        surface (where the lattice sum exceeds 1 + 1e-3, i.e.
        wendlandC2/C4 at h/dx 1.3, the layers that miss less than that
        excess are above 1); grad Gamma normal to the face (tangential part
        < 1e-10/h) and pointing into the fluid, grad Gamma . n_out < 0
        (-grad Gamma is the outward normal estimate); the pressure term of
        the uniform pressure in the outermost layer points out of the fluid,
        dUdt . n_out > 0.1 p0/(rho0 h), tangential part < 1e-10 p0/(rho0 h).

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


//- Slab of the lattice: periodic in every direction but y (d = 1)
template<int D>
std::array<int, D> slabSize();

template<>
std::array<int, 2> slabSize<2>() { return {{16, 22}}; }

template<>
std::array<int, 3> slabSize<3>() { return {{14, 18, 14}}; }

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
    const double rho0 = 1000, p0 = 250;
    termLattice<D> L(name, hdx, slabSize<D>(), dx, slabPeriodic<D>(), rho0);
    const latticeSums<D> S(L.kern(), L.h, dx);
    const latticeTolerance tol(name, hdx);
    modelEntries e;
    e.shifting = "type fickian;";
    const caseModels models(e, rho0);
    for (label i = 0; i < L.ps.nOwned; ++i) L.ps.p[i] = p0;
    L.passes(models);
    const std::vector<double>& G = L.ps.scalarField("Gamma");
    const std::vector<Vec<D>>& gG = L.ps.vectorField("gradGamma");
    const std::vector<Vec<D>>& acc = L.dUdt();
    const double aScale = p0/(rho0*L.h);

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
            EXPECT_LT(mag(acc[i])/aScale, 1e-10 + 2*S.ambG*L.h)
                << name << " " << D << "D h/dx " << hdx
                << " pressure term of a uniform pressure, interior"
                << " (tolerance 1e-10 p0/(rho0 h))";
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
                EXPECT_GT(G[i], 0.5) << where << "Gamma at the surface";
                EXPECT_GT(acc[i][1]*nOut, 0.1*aScale)
                    << where << "pressure term of a uniform pressure at the"
                    << " surface: outward, more than 0.1 p0/(rho0 h)";
                for (int d = 0; d < D; ++d)
                {
                    if (d == 1) continue;
                    EXPECT_LT(std::abs(acc[i][d])/aScale, 1e-10 + 2*S.ambG*L.h)
                        << where << "tangential pressure term at the surface";
                }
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

TEST_P(lattice2D, kernelSumsAndUniformPressure)
{
    checkGamma<2>(std::get<0>(GetParam()), std::get<1>(GetParam()));
}

TEST_P(lattice3D, kernelSumsAndUniformPressure)
{
    checkGamma<3>(std::get<0>(GetParam()), std::get<1>(GetParam()));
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
