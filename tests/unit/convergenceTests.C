/*---------------------------------------------------------------------------*\
Description
    Convergence under refinement at fixed h/dx on the periodic unit square:
    f = sin(2 pi x) sin(2 pi y), dx = 1/20, 1/40, 1/80.  The max-norm errors
    over the particles of the smoothed value <f> against f and of the
    difference-form gradient <grad f> against the exact gradient must fall
    with an observed order p = log2(e(dx)/e(dx/2)) in [1, 2.5] (second
    order: the kernel's second moment).  The table (dx, error, order) is
    printed, also for the renormalised gradient, whose order is checked
    for every kernel.  At fixed h/dx the lattice-sum error (Gamma - 1,
    M - I) does not fall with dx: for the compact kernels at h/dx = 1.3
    (wendlandC2/C4, cubicSpline: 1e-2) it is an error floor above the
    smoothing error at these dx, so <f> and the difference-form <grad f>
    cannot show their order there; those two orders are checked where
    latticeTolerance::smallLatticeError().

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

class convergence2D : public ::testing::TestWithParam<kernelHdx> {};

} // End anonymous namespace


TEST_P(convergence2D, smoothedValueAndGradient)
{
    const std::string name = std::get<0>(GetParam());
    const double hdx = std::get<1>(GetParam());
    const double k = 2*M_PI;

    const std::vector<int> nList{20, 40, 80};
    std::vector<double> dxs, eF, eG, eGL;

    for (const int n : nList)
    {
        const double dx = 1.0/n;
        latticeBlock<2> L(name, hdx, {{n, n}}, dx, {{true, true}});
        const auto ops = L.ops();
        const std::vector<double> f = L.scalarField
        (
            [&](const Vec<2>& x) { return std::sin(k*x[0])*std::sin(k*x[1]); }
        );
        const std::vector<double> sf = ops.smoothed(f);
        const std::vector<Vec<2>> g = ops.gradient(f);
        const std::vector<Vec<2>> gL = ops.renormalisedGradient(f);

        double ef = 0, eg = 0, egl = 0;
        for (label i = 0; i < L.ps.nOwned; ++i)
        {
            const Vec<2>& x = L.ps.x[i];
            Vec<2> ge;
            ge[0] = k*std::cos(k*x[0])*std::sin(k*x[1]);
            ge[1] = k*std::sin(k*x[0])*std::cos(k*x[1]);
            ef = std::max(ef, std::abs(sf[i] - f[i]));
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
        name.c_str(), hdx, "dx", "err <f>", "order", "err <grad>", "order",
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
            EXPECT_GE(pF, 1.0) << name << " <f> order at dx = " << dxs[r];
            EXPECT_LE(pF, 2.5) << name << " <f> order at dx = " << dxs[r];
            EXPECT_GE(pG, 1.0) << name << " <grad f> order at dx = " << dxs[r];
            EXPECT_LE(pG, 2.5) << name << " <grad f> order at dx = " << dxs[r];
        }
    }
    if (!latticeTolerance(name, hdx).smallLatticeError())
    {
        std::printf
        (
            "    (orders of <f>, <grad f> not checked for %s at h/dx %.1f:"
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
