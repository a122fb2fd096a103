/*---------------------------------------------------------------------------*\
Description
    Shared helpers of the libSPH unit tests: kernel construction from a name,
    regular particle lattices (blocks with free faces or periodic
    directions) with their cell list, field helpers, and the dimension
    dispatch of the inline kernel evaluators.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef sphTestHelpers_H
#define sphTestHelpers_H

#include "kernelDispatch.H"
#include "particleSet.H"
#include "cellList.H"
#include "periodicHalos.H"
#include "dictionary.H"

#include <Eigen/Dense>

#include <gtest/gtest.h>
#include <gtest/gtest-spi.h>
#include <array>
#include <vector>
#include <string>
#include <cmath>
#include <cstdio>

namespace sphTest
{

using namespace Foam;
using namespace Foam::SPH;

//- The five kernels, in the order of kernelKind
inline const std::vector<std::string>& kernelNames()
{
    static const std::vector<std::string> names
    {
        "wendlandC2", "wendlandC4", "cubicSpline", "quinticSpline", "gaussian"
    };
    return names;
}


//- Runs the checks of a loop over many particles / samples and reports
//  only the first few failures (then the total), so that a broken
//  operator gives a short log rather than one failure per particle:
//      limitedChecks lim;
//      for (...) lim([&]{ EXPECT_NEAR(...) << ...; });
class limitedChecks
{
    const int max_;
    int shown_ = 0;
    int failed_ = 0;

public:

    explicit limitedChecks(const int max = 8) : max_(max) {}

    template<class Fn>
    void operator()(Fn&& fn)
    {
        ::testing::TestPartResultArray results;
        {
            ::testing::ScopedFakeTestPartResultReporter reporter
            (
                ::testing::ScopedFakeTestPartResultReporter::
                    INTERCEPT_ONLY_CURRENT_THREAD,
                &results
            );
            fn();
        }
        for (int k = 0; k < results.size(); ++k)
        {
            const ::testing::TestPartResult& r = results.GetTestPartResult(k);
            ++failed_;
            if (shown_ < max_)
            {
                ++shown_;
                ADD_FAILURE_AT
                (
                    r.file_name() ? r.file_name() : "?", r.line_number()
                ) << r.message();
            }
        }
    }

    int failed() const { return failed_; }

    ~limitedChecks()
    {
        if (failed_ > shown_)
        {
            ADD_FAILURE()
                << failed_ << " failed checks in this loop, the first "
                << shown_ << " shown";
        }
    }
};


//- Parameters (kernel name, h/dx) of the suites run for every kernel at the
//  two h/dx of interest
inline auto allKernelsBothHdx()
{
    return ::testing::Combine
    (
        ::testing::ValuesIn(kernelNames()),
        ::testing::Values(1.3, 2.0)
    );
}


//- Kernel of the given type, dimension and h/dx
inline autoPtr<kernel> makeKernel
(
    const std::string& type,
    const label dim,
    const scalar hdx = 1.3
)
{
    dictionary dict;
    dict.add("type", word(type));
    dict.add("hdx", hdx);
    return kernel::New(dict, dim);
}


//- Call fn(K) with the inline evaluator of k for the run-time dimension
template<class Fn>
inline void withInlineKernel(const kernel& k, const double h, Fn&& fn)
{
    if (k.dim() == 2)
    {
        visitKernel<2>(k, h, fn);
    }
    else
    {
        visitKernel<3>(k, h, fn);
    }
}


//- A regular lattice block of n[0] x ... x n[D-1] particles, spacing dx,
//  particle k at ((i+0.5) dx, (j+0.5) dx, ...), filling [0, n dx] along
//  each direction.  Directions flagged periodic get halo images; the others
//  are free faces (the particles end there, void beyond).  rho = rho0,
//  m = rho0 dx^D, so that V = dx^D.
template<int D>
struct latticeBlock
{
    typedef Vec<D> vec;

    particleSet<D> ps;
    cellList<D> cells;
    autoPtr<kernel> kern;
    double dx, h, R;
    std::array<int, D> n;
    std::array<bool, D> periodic;

    latticeBlock
    (
        const std::string& kernelName,
        const double hdx,
        const std::array<int, D>& nn,
        const double spacing,
        const std::array<bool, D>& per = std::array<bool, D>{},
        const double rho0 = 1000.0
    )
    :
        kern(makeKernel(kernelName, D, hdx)),
        dx(spacing),
        h(hdx*spacing),
        R(kern->support(hdx*spacing)),
        n(nn),
        periodic(per)
    {
        label total = 1;
        for (int d = 0; d < D; ++d) total *= n[d];
        ps.resize(total);
        for (label k = 0; k < total; ++k)
        {
            label rest = k;
            for (int d = 0; d < D; ++d)
            {
                const label i = rest % n[d];
                rest /= n[d];
                ps.x[k][d] = (i + 0.5)*dx;
            }
            ps.rho[k] = rho0;
            ps.m[k] = rho0*std::pow(dx, D);
            ps.id[k] = k;
        }
        ps.nOwned = total;

        periodicBox<D> box;
        bool any = false;
        for (int d = 0; d < D; ++d)
        {
            box.lo[d] = 0;
            box.hi[d] = n[d]*dx;
            box.periodic[d] = periodic[d];
            any = any || periodic[d];
        }
        if (any)
        {
            makePeriodicHalos(ps, box, R);
        }
        cells.build(ps.x, ps.size(), R);
    }

    //- Block length along d
    double length(const int d) const { return n[d]*dx; }

    //- Distance of owned particle i from the lower / upper face along d
    //  (infinite along periodic directions)
    double distLo(const label i, const int d) const
    {
        return periodic[d] ? HUGE_VAL : ps.x[i][d];
    }
    double distHi(const label i, const int d) const
    {
        return periodic[d] ? HUGE_VAL : length(d) - ps.x[i][d];
    }

    //- Distance to the nearest free face
    double faceDistance(const label i) const
    {
        double s = HUGE_VAL;
        for (int d = 0; d < D; ++d)
        {
            s = std::min(s, std::min(distLo(i, d), distHi(i, d)));
        }
        return s;
    }

    //- Whole support inside the lattice (no missing neighbour): the
    //  nearest missing site beyond a face is half a spacing beyond it; a
    //  site at exactly r = R (to rounding) is no neighbour (W(R) = 0)
    bool fullSupport(const label i) const
    {
        return faceDistance(i) + 0.5*dx >= R*(1 - 1e-9);
    }

    //- Field f(x) on every entry (owned and halo)
    template<class Fn>
    std::vector<double> scalarField(Fn&& f) const
    {
        std::vector<double> v(ps.size());
        for (label i = 0; i < ps.size(); ++i) v[i] = f(ps.x[i]);
        return v;
    }

    template<class Fn>
    std::vector<vec> vectorField(Fn&& f) const
    {
        std::vector<vec> v(ps.size());
        for (label i = 0; i < ps.size(); ++i) v[i] = f(ps.x[i]);
        return v;
    }
};


//- fn(o, |o|^2) for every integer offset o of the D-dimensional lattice
//  with |o_d| <= m (o[d] = 0 for d >= D)
template<int D, class Fn>
void forEachLatticeOffset(const int m, Fn&& fn)
{
    const int span = 2*m + 1;
    long total = 1;
    for (int d = 0; d < D; ++d) total *= span;
    for (long c = 0; c < total; ++c)
    {
        long rest = c;
        int o[3] = {0, 0, 0};
        long o2 = 0;
        for (int d = 0; d < D; ++d)
        {
            o[d] = int(rest % span) - m;
            rest /= span;
            o2 += long(o[d])*o[d];
        }
        fn(o, o2);
    }
}


//- Reference lattice sums of the infinite regular lattice of spacing dx
//  (V = dx^D), summed over the integer offsets o with r = |o| dx < R with
//  the virtual kernel functions (independent of the pair loop's inline
//  path):
//      Gamma = sum_o W(r) V                       (o = 0 included)
//      M     = -sum_{o != 0} F(r) x_o x_o^T V     (F = (1/r) dW/dr)
//  For the continuous kernel Gamma = 1 and M = I; on the lattice they
//  differ by the lattice-sum (quadrature) error of the kernel.
//  Sites at r = R to within rounding are included by one computation of r
//  and not by another: the 'amb' bounds are what they can change (zero
//  unless W or F jumps at R: the truncated gaussian's F does)
template<int D>
struct latticeSums
{
    double Gamma = 0;
    Eigen::Matrix<double, D, D> M = Eigen::Matrix<double, D, D>::Zero();
    double ambW = 0;    // bound on the change of Gamma
    double ambG = 0;    // bound on |change of sum F x_o V|
    double ambM = 0;    // bound on |change of M| (Frobenius)

    //- Largest |M - I| entry-wise (max norm)
    double momentError() const
    {
        return (M - Eigen::Matrix<double, D, D>::Identity()).cwiseAbs().maxCoeff();
    }

    //- Operator 2-norm of M - I: bounds |M a - a|/|a|
    double momentNorm() const
    {
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> es
        (
            M - Eigen::Matrix<double, D, D>::Identity()
        );
        return es.eigenvalues().cwiseAbs().maxCoeff();
    }

    latticeSums(const kernel& k, const double h, const double dx)
    {
        const double R = k.support(h);
        const double V = std::pow(dx, D);
        const int m = int(std::ceil(R/dx)) + 1;
        const double Wm = std::abs(k.W(R*(1 - 1e-12), h));
        const double Fm = std::abs(k.dWdr(R*(1 - 1e-12), h))/R;

        forEachLatticeOffset<D>(m, [&](const int o[3], const long o2)
        {
            const double r = dx*std::sqrt(double(o2));
            if (std::abs(r - R) < 1e-9*R)
            {
                ambW += Wm*V;
                ambG += Fm*r*V;
                ambM += Fm*r*r*V;
            }
            if (!(r < R)) return;
            Gamma += k.W(r, h)*V;
            if (o2 == 0) return;
            const double F = k.dWdr(r, h)/r;
            for (int a = 0; a < D; ++a)
            {
                for (int b = 0; b < D; ++b)
                {
                    M(a, b) -= F*(o[a]*dx)*(o[b]*dx)*V;
                }
            }
        });
    }
};


//- Tolerances of the lattice-sum identities on a regular lattice, for
//  h/dx = 1.3 and 2.0 (2D and 3D): |Gamma - 1| <= gamma and |M - I| <=
//  moment (M as in latticeSums; M governs the interior error of the
//  difference-form gradient, divergence and Morris Laplacian).  1e-3 where
//  the kernel's lattice sum allows it; the compact kernels at small h/dx
//  have lattice-sum errors above that (measured on the infinite lattice,
//  max over 2D/3D, in the comments), so their bound is stated separately.
//  The truncated gaussian's dW/dr jumps at R = 3h, and at h/dx = 2
//  (R = 6 dx) lattice sites lie at exactly r = R: M is ambiguous by
//  ~1e-3 there (latticeSums::ambM).
struct latticeTolerance
{
    double gamma;
    double moment;

    latticeTolerance(const std::string& kernel, const double hdx)
    :
        gamma(1e-3),
        moment(1e-3)
    {
        const bool small = (hdx < 1.5);
        if (kernel == "wendlandC2")
        {
            if (small) { gamma = 1.5e-2; moment = 4e-2; }   // 1.05e-2, 2.61e-2
            else       { gamma = 2e-3;   moment = 1.5e-3; } // 1.21e-3, 8.0e-4
        }
        else if (kernel == "wendlandC4")
        {
            if (small) { gamma = 1.5e-2; moment = 2.5e-2; } // 8.6e-3, 1.63e-2
            else       { moment = 2e-3; }                   // 4.2e-4, 1.31e-3
        }
        else if (kernel == "cubicSpline")
        {
            if (small) { gamma = 5e-3; moment = 1.5e-2; }   // 2.7e-3, 1.05e-2
            else       { moment = 1.5e-3; }                 // 7.9e-5, 9.0e-4
        }
        else if (kernel == "gaussian")
        {
            if (!small) { moment = 3e-3; }                  // 4.1e-4 + ambiguity
        }
        // quinticSpline: 1.2e-4, 6.1e-4 (h/dx 1.3); 7.7e-7, 6.7e-6 (2.0)
        // gaussian h/dx 1.3: 7.5e-5, 5.7e-4
    }

    //- Lattice error small enough for the second-order smoothing error to
    //  dominate at dx = 1/80 (convergence tests)
    bool smallLatticeError() const
    {
        return gamma <= 2e-3 && moment <= 3e-3;
    }
};


//- Label for parameterised test names
inline std::string hdxLabel(const double hdx)
{
    char buf[32];
    std::snprintf(buf, sizeof(buf), "hdx%02d", int(std::lround(10*hdx)));
    return buf;
}

} // End namespace sphTest

#endif
