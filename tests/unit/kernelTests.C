/*---------------------------------------------------------------------------*\
Description
    Kernel properties, for each of the five kernels in 2D and 3D:
      - normalisation: integral of W over the plane / space = 1 within 1e-6
        (composite Simpson in r, breakpoints of the piecewise kernels on
        interval ends), for the virtual W and the inline K.W, at two h;
      - dW/dr (virtual kernel::dWdr and inline K.F(r) r) against a central
        finite difference of W, relative 1e-6 where |dW/dr| > 1e-3 max;
      - W >= 0 and non-increasing in r on [0, 1.2 R];
      - W = 0, dW/dr = 0 and F = 0 beyond the support radius (exactly, from
        r = R (1 + 1e-12)); at r = R, W within 1e-12 W(0) (r/h rounds to
        just below qMax for some h); W -> 0 continuously at R;
      - inline and virtual evaluations agree to 1e-13 (relative to W(0),
        max |dW/dr|), K.R = support(h), K.W0() = W(0).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "sphTestHelpers.H"
#include <algorithm>
#include <tuple>

using namespace sphTest;

namespace
{

typedef std::tuple<std::string, int> kernelDim;

class kernelProperties
:
    public ::testing::TestWithParam<kernelDim>
{
protected:

    std::string name() const { return std::get<0>(GetParam()); }
    int dim() const { return std::get<1>(GetParam()); }
};


//- Composite Simpson of g(r) over [0, R] with N intervals (N even)
template<class G>
double simpson(G&& g, const double R, const int N)
{
    const double dr = R/N;
    double s = g(0.0) + g(R);
    for (int k = 1; k < N; ++k)
    {
        s += (k % 2 ? 4.0 : 2.0)*g(k*dr);
    }
    return s*dr/3.0;
}

double shellMeasure(const int dim, const double r)
{
    return dim == 2 ? 2*M_PI*r : 4*M_PI*r*r;
}

// Breakpoints of the piecewise kernels are at integer q: with 6000
// intervals over qMax (2 or 3) every integer q is an interval end
const int nQuad = 6000;

} // End anonymous namespace


TEST_P(kernelProperties, integratesToOne)
{
    const int D = dim();
    autoPtr<kernel> k = makeKernel(name(), D);

    for (const double h : {1.0, 0.037})
    {
        const double R = k->support(h);

        const double Iv = simpson
        (
            [&](double r) { return k->W(r, h)*shellMeasure(D, r); },
            R, nQuad
        );
        EXPECT_NEAR(Iv, 1.0, 1e-6)
            << name() << " " << D << "D, h = " << h << " (virtual W)";

        double Ii = 0;
        withInlineKernel
        (
            k(), h,
            [&](const auto& K)
            {
                Ii = simpson
                (
                    [&](double r) { return K.W(r)*shellMeasure(D, r); },
                    K.R, nQuad
                );
            }
        );
        EXPECT_NEAR(Ii, 1.0, 1e-6)
            << name() << " " << D << "D, h = " << h << " (inline K.W)";
    }
}


TEST_P(kernelProperties, derivativeMatchesFiniteDifference)
{
    const int D = dim();
    autoPtr<kernel> k = makeKernel(name(), D);
    const double h = 0.8;
    const double R = k->support(h);
    const double eps = 1e-5*h;
    const int nSample = 2000;

    double maxSlope = 0;
    for (int s = 0; s <= nSample; ++s)
    {
        maxSlope = std::max(maxSlope, std::abs(k->dWdr(s*R/nSample, h)));
    }
    ASSERT_GT(maxSlope, 0) << name();

    withInlineKernel
    (
        k(), h,
        [&](const auto& K)
        {
            int nChecked = 0;
            limitedChecks lim;
            for (int s = 0; s < nSample; ++s)
            {
                // Sample points off the breakpoints (integer q)
                const double r = (s + 0.37)*R/nSample;
                const double q = r/h;
                if (std::abs(q - std::round(q)) < 4*eps/h) continue;
                if (r + eps >= R) continue;

                const double fd = (k->W(r + eps, h) - k->W(r - eps, h))/(2*eps);
                const double dv = k->dWdr(r, h);
                const double di = K.F(r)*r;

                if (std::abs(fd) < 1e-3*maxSlope) continue;
                ++nChecked;
                lim([&]
                {
                    EXPECT_NEAR(dv, fd, 1e-6*std::abs(fd))
                        << name() << " " << D << "D virtual dWdr at q = " << q;
                    EXPECT_NEAR(di, fd, 1e-6*std::abs(fd))
                        << name() << " " << D << "D inline F*r at q = " << q;
                });
            }
            EXPECT_GT(nChecked, nSample/2) << name();

            // F is finite at r -> 0 (no division by r) and continuous there
            const double F0 = K.F(0.0);
            EXPECT_TRUE(std::isfinite(F0)) << name();
            EXPECT_NEAR(K.F(1e-6*h), F0, 1e-4*std::abs(F0)) << name();
        }
    );
}


TEST_P(kernelProperties, nonNegativeAndNonIncreasing)
{
    const int D = dim();
    autoPtr<kernel> k = makeKernel(name(), D);
    const double h = 1.1;
    const double R = k->support(h);
    const int nSample = 100000;

    double prev = k->W(0, h);
    ASSERT_GT(prev, 0) << name();
    for (int s = 0; s <= nSample; ++s)
    {
        const double r = 1.2*R*s/nSample;
        const double w = k->W(r, h);
        ASSERT_GE(w, 0.0) << name() << " " << D << "D at r/R = " << r/R;
        ASSERT_LE(w, prev*(1 + 1e-14)) << name() << " at r/R = " << r/R;
        ASSERT_LE(k->dWdr(r, h), 0.0) << name() << " at r/R = " << r/R;
        prev = w;
    }
}


TEST_P(kernelProperties, zeroAtAndBeyondSupport)
{
    const int D = dim();
    autoPtr<kernel> k = makeKernel(name(), D);

    for (const double h : {1.0, 0.013, 0.7})
    {
        const double R = k->support(h);
        withInlineKernel
        (
            k(), h,
            [&](const auto& K)
            {
                EXPECT_DOUBLE_EQ(K.R, R) << name();
                const double W0 = K.W0();

                // Exactly zero beyond R; at r = R itself q = r/h may round
                // to just below qMax (pair loops never evaluate r >= R):
                // W within 1e-12 W(0) there, dW/dr not checked (the
                // truncated gaussian's dW/dr jumps at R)
                EXPECT_LE(std::abs(k->W(R, h)), 1e-12*W0) << name() << " at r = R";
                EXPECT_LE(std::abs(K.W(R)), 1e-12*W0) << name() << " at r = R";
                for (const double f : {1 + 1e-12, 1.001, 1.5, 10.0, 1e6})
                {
                    const double r = f*R;
                    EXPECT_EQ(k->W(r, h), 0.0) << name() << " r/R = " << f;
                    EXPECT_EQ(k->dWdr(r, h), 0.0) << name() << " r/R = " << f;
                    EXPECT_EQ(K.W(r), 0.0) << name() << " r/R = " << f;
                    EXPECT_EQ(K.F(r), 0.0) << name() << " r/R = " << f;
                }
                // Continuous at the support: W -> 0 as r -> R
                EXPECT_LT(K.W(R*(1 - 1e-9)), 1e-8*W0) << name();
                EXPECT_LT(k->W(R*(1 - 1e-9), h), 1e-8*W0) << name();
            }
        );
    }
}


TEST_P(kernelProperties, inlineAgreesWithVirtual)
{
    const int D = dim();
    autoPtr<kernel> k = makeKernel(name(), D);
    EXPECT_EQ(k->dim(), D);
    EXPECT_EQ(k->type(), word(name()));
    // kernelKind enumerates the kernels in the order of kernelNames()
    const auto pos =
        std::find(kernelNames().begin(), kernelNames().end(), name())
      - kernelNames().begin();
    EXPECT_EQ(int(k->kind()), int(pos)) << name();

    for (const double h : {1.0, 0.021})
    {
        const double R = k->support(h);
        withInlineKernel
        (
            k(), h,
            [&](const auto& K)
            {
                const double W0 = k->W(0, h);
                EXPECT_NEAR(K.W0(), W0, 1e-14*W0) << name();
                double maxSlope = 0;
                for (int s = 0; s <= 1000; ++s)
                {
                    maxSlope = std::max(maxSlope, std::abs(k->dWdr(s*R/1000, h)));
                }
                limitedChecks lim;
                for (int s = 0; s <= 5000; ++s)
                {
                    const double r = 1.1*R*s/5000;
                    lim([&]
                    {
                        EXPECT_NEAR(K.W(r), k->W(r, h), 1e-13*W0)
                            << name() << " r/R = " << r/R;
                        EXPECT_NEAR(K.F(r)*r, k->dWdr(r, h), 1e-13*maxSlope)
                            << name() << " r/R = " << r/R;
                    });
                }
            }
        );
    }
}


INSTANTIATE_TEST_SUITE_P
(
    allKernels,
    kernelProperties,
    ::testing::Combine
    (
        ::testing::ValuesIn(kernelNames()),
        ::testing::Values(2, 3)
    ),
    [](const ::testing::TestParamInfo<kernelDim>& info)
    {
        return std::get<0>(info.param) + "_" + std::to_string(std::get<1>(info.param)) + "D";
    }
);
