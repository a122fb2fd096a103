/*---------------------------------------------------------------------------*\
Description
    Convergence under refinement at fixed h/dx on the periodic unit square,
    of the terms in the solver's rate loop (evaluatePasses, g = 0, rho =
    rho0): f = sin(2 pi x) sin(2 pi y), dx = 1/20, 1/40, 1/80:
      - pressure term of p = f: -rho0 dUdt against grad f, without and with
        the momentum kernel correction (renormalised);
      - laminar viscosity of u = (f, 0): dUdt_x/nu against lap f = -8 pi^2 f.
    The max-norm errors over the particles (over |k| = 2 pi, resp. 8 pi^2)
    must fall with an observed order p = log2(e(dx)/e(dx/2)) in [1, 2.5]
    (second order: the kernel's second moment).  The table (dx, error,
    order) is printed; the order of the renormalised gradient is checked
    for every kernel.  At fixed h/dx the lattice-sum error (M - I) does not
    fall with dx: for the compact kernels at h/dx = 1.3 (wendlandC2/C4,
    cubicSpline: 1e-2) it is an error floor above the smoothing error at
    these dx, so the uncorrected gradient and the Laplacian cannot show
    their order there; those two orders are checked where
    latticeTolerance::smallLatticeError().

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

class convergence2D : public ::testing::TestWithParam<kernelHdx> {};

} // End anonymous namespace


TEST_P(convergence2D, pressureGradientAndLaplacian)
{
    const std::string name = std::get<0>(GetParam());
    const double hdx = std::get<1>(GetParam());
    const double k = 2*M_PI;

    const std::vector<int> nList{20, 40, 80};
    std::vector<double> dxs, eF, eG, eGL;

    for (const int n : nList)
    {
        const double dx = 1.0/n;
        const double rho0 = 1000, nu = 1e-3;
        termLattice<2> L(name, hdx, {{n, n}}, dx, {{true, true}}, rho0);
        const std::vector<double> f = L.scalarField
        (
            [&](const Vec<2>& x) { return std::sin(k*x[0])*std::sin(k*x[1]); }
        );
        for (label i = 0; i < L.ps.nOwned; ++i) L.ps.p[i] = f[i];

        const caseModels plain(modelEntries(), rho0);
        L.passes(plain);
        std::vector<Vec<2>> g(L.dUdt());

        modelEntries ec;
        ec.kgcMomentum = true;
        const caseModels corrected(ec, rho0);
        L.passes(corrected);
        std::vector<Vec<2>> gL(L.dUdt());
        for (label i = 0; i < L.ps.nOwned; ++i)
        {
            g[i] *= -rho0;
            gL[i] *= -rho0;
        }

        modelEntries ev;
        ev.viscosity = "type laminar; nu 1e-3;";
        const caseModels laminar(ev, rho0);
        for (label i = 0; i < L.ps.nOwned; ++i)
        {
            L.ps.p[i] = 0;
            L.ps.U[i] = Vec<2>::zero();
            L.ps.U[i][0] = f[i];
        }
        L.passes(laminar);
        std::vector<double> lap(L.ps.nOwned);
        for (label i = 0; i < L.ps.nOwned; ++i) lap[i] = L.dUdt()[i][0]/nu;

        double ef = 0, eg = 0, egl = 0;
        for (label i = 0; i < L.ps.nOwned; ++i)
        {
            const Vec<2>& x = L.ps.x[i];
            Vec<2> ge;
            ge[0] = k*std::cos(k*x[0])*std::sin(k*x[1]);
            ge[1] = k*std::sin(k*x[0])*std::cos(k*x[1]);
            ef = std::max(ef, std::abs(lap[i] + 2*k*k*f[i])/(2*k*k));
            eg = std::max(eg, mag(g[i] - ge)/k);
            egl = std::max(egl, mag(gL[i] - ge)/k);
        }
        dxs.push_back(dx);
        eF.push_back(ef);
        eG.push_back(eg);
        eGL.push_back(egl);
    }

    std::printf
    (
        "    convergence, %s h/dx %.1f, f = sin(2 pi x) sin(2 pi y), periodic"
        " unit square (max errors; gradient errors over |k| = 2 pi)\n"
        "    %8s  %12s %6s  %12s %6s  %12s %6s\n",
        name.c_str(), hdx, "dx", "err lap", "order", "err <grad>", "order",
        "err renorm", "order"
    );
    for (size_t r = 0; r < dxs.size(); ++r)
    {
        if (r == 0)
        {
            std::printf
            (
                "    %8.5f  %12.4e %6s  %12.4e %6s  %12.4e %6s\n",
                dxs[r], eF[r], "-", eG[r], "-", eGL[r], "-"
            );
        }
        else
        {
            const double pF = std::log2(eF[r - 1]/eF[r]);
            const double pG = std::log2(eG[r - 1]/eG[r]);
            const double pGL = std::log2(eGL[r - 1]/eGL[r]);
            std::printf
            (
                "    %8.5f  %12.4e %6.2f  %12.4e %6.2f  %12.4e %6.2f\n",
                dxs[r], eF[r], pF, eG[r], pG, eGL[r], pGL
            );
            EXPECT_GE(pGL, 1.0) << name << " renormalised order at dx = " << dxs[r];
            EXPECT_LE(pGL, 2.5) << name << " renormalised order at dx = " << dxs[r];
            if (!latticeTolerance(name, hdx).smallLatticeError()) continue;
            EXPECT_GE(pF, 1.0) << name << " Laplacian order at dx = " << dxs[r];
            EXPECT_LE(pF, 2.5) << name << " Laplacian order at dx = " << dxs[r];
            EXPECT_GE(pG, 1.0) << name << " gradient order at dx = " << dxs[r];
            EXPECT_LE(pG, 2.5) << name << " gradient order at dx = " << dxs[r];
        }
    }
    if (!latticeTolerance(name, hdx).smallLatticeError())
    {
        std::printf
        (
            "    (orders of the Laplacian and gradient not checked for %s at h/dx %.1f:"
            " lattice-sum error floor ~1e-2, see latticeTolerance)\n",
            name.c_str(), hdx
        );
    }
    std::fflush(stdout);
}


INSTANTIATE_TEST_SUITE_P
(
    kernels,
    convergence2D,
    allKernelsBothHdx(),
    paramName
);
