/*---------------------------------------------------------------------------*\
Description
    The free-surface indicator of renormalisationTerm (nearSurface(): the
    smallest eigenvalue lambda of M below freeSurface::matrixEigenvalue,
    Marrone et al. 2010) and the normal -grad Gamma/|grad Gamma| of
    kernelSumsTerm, in the solver's rate loop (detail::rateLoop over the
    list renormalisationTerm, kernelSumsTerm and a probe term that copies
    the accumulator's nearSurface() and lambda), wendlandC2, on lattices
    with known surfaces: a slab with a plane free face (periodic along it,
    2D h/dx 1.3 and 2.0, 3D h/dx 2.0), a free square block (faces and
    corners) and a disk.  The outermost layer (within 0.75 dx of the
    surface) must be flagged, particles deeper than the kernel support must
    not; at the plane face lambda < freeSurface::matrixEigenvalue and the
    normal is within 0.99 of the face normal, interior lambda = 1 within
    0.03; the corner normal points out along the diagonal (both components
    > 0.5); the disk's normals are radial within 30 degrees.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "pairTermTestHelpers.H"
#include <functional>

using namespace Foam;
using namespace Foam::SPH;
using namespace sphTest;

namespace
{

//- The indicator and the normals of the loop
template<int D>
struct surfaceResult
{
    std::vector<int> surface;
    std::vector<double> lambda;
    std::vector<Vec<D>> normal;
};


template<int D>
surfaceResult<D> detect(termLattice<D>& L)
{
    L.update();
    evaluationState<D> s(L.state());
    surfaceResult<D> r;
    const label n = L.ps.size();
    r.surface.resize(n);
    r.lambda.resize(n);
    std::vector<int> formed(n);
    L.withKernel([&](const auto& K)
    {
        detail::rateLoop<D>
        (
            K, s, L.cells,
            renormalisationTerm<D>(s, false),
            kernelSumsTerm<D>(s, K.W0()),
            renormalisationProbe<D>{r.surface.data(), r.lambda.data(), formed.data()}
        );
    });
    const std::vector<Vec<D>>& gG = L.ps.vectorField("gradGamma");
    r.normal.resize(n);
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        const double g = mag(gG[i]);
        r.normal[i] = g > 0 ? (-1.0/g)*gG[i] : Vec<D>::zero();
    }
    return r;
}


template<int D>
void checkFlags
(
    const particleSet<D>& ps,
    const surfaceResult<D>& fs,
    const std::function<double(const Vec<D>&)>& depth,   // distance to the surface
    const double dx,
    const double R,
    const char* what
)
{
    label outerMissed = 0, innerFlagged = 0, nOuter = 0, nInner = 0;
    for (label i = 0; i < ps.nOwned; ++i)
    {
        const double d = depth(ps.x[i]);
        if (d < 0.75*dx)
        {
            ++nOuter;
            outerMissed += !fs.surface[i];
        }
        else if (d > R)
        {
            ++nInner;
            innerFlagged += fs.surface[i];
        }
    }
    EXPECT_GT(nOuter, 0) << what;
    EXPECT_GT(nInner, 0) << what;
    EXPECT_EQ(outerMissed, 0) << what << ": outermost-layer particles not flagged";
    EXPECT_EQ(innerFlagged, 0) << what << ": particles deeper than the support flagged";
}

} // End anonymous namespace


template<int D>
void checkPlaneFace(const double hdx)
{
    {
        // periodic in x (z), free faces at y = 0 and y = top
        std::array<int, D> n;
        for (int d = 0; d < D; ++d) n[d] = (D == 2 ? 40 : 12);
        n[1] = 24;
        termLattice<D> b("wendlandC2", hdx, n, 0.01, slabPeriodic<D>());
        const auto fs = detect(b);
        const double top = 24*0.01;
        checkFlags<D>
        (
            b.ps, fs,
            [&](const Vec<D>& x) { return std::min(x[1], top - x[1]); },
            b.dx, b.R, "plane face"
        );
        for (label i = 0; i < b.ps.nOwned; ++i)
        {
            if (top - b.ps.x[i][1] < 0.75*b.dx)
            {
                EXPECT_GT(fs.normal[i][1], 0.99) << "normal at the top face";
                EXPECT_LT(fs.lambda[i], freeSurface::matrixEigenvalue)
                    << "lambda at the top face";
            }
            if (std::min(b.ps.x[i][1], top - b.ps.x[i][1]) > b.R)
            {
                EXPECT_NEAR(fs.lambda[i], 1.0, 0.03) << "interior lambda";
            }
        }
    }
}


TEST(renormalisationTerm, nearSurfacePlaneFace2D)
{
    checkPlaneFace<2>(1.3);
    checkPlaneFace<2>(2.0);
}

TEST(renormalisationTerm, nearSurfacePlaneFace3D)
{
    checkPlaneFace<3>(2.0);
}


TEST(renormalisationTerm, nearSurfaceSquareBlockWithCorners)
{
    termLattice<2> b("wendlandC2", 2.0, {{30, 30}}, 0.01);
    const auto fs = detect(b);
    const double L = 0.3;
    checkFlags<2>
    (
        b.ps, fs,
        [&](const Vec<2>& x)
        {
            return std::min(std::min(x[0], L - x[0]), std::min(x[1], L - x[1]));
        },
        b.dx, b.R, "square block"
    );
    // the corner normal points out along the diagonal
    for (label i = 0; i < b.ps.nOwned; ++i)
    {
        if (b.ps.x[i][0] > L - b.dx && b.ps.x[i][1] > L - b.dx)
        {
            EXPECT_GT(fs.normal[i][0], 0.5);
            EXPECT_GT(fs.normal[i][1], 0.5);
        }
    }
}


TEST(renormalisationTerm, nearSurfaceDisk)
{
    // lattice points inside a circle of radius 0.2 centred at (0.25, 0.25)
    termLattice<2> b("wendlandC2", 2.0, {{50, 50}}, 0.01);
    const double rc = 0.2;
    std::vector<bool> keep(b.ps.nOwned);
    for (label i = 0; i < b.ps.nOwned; ++i)
    {
        keep[i] = std::hypot(b.ps.x[i][0] - 0.25, b.ps.x[i][1] - 0.25) < rc;
    }
    b.ps.compact(keep);
    b.cells.build(b.ps.x, b.ps.size(), b.R);
    const auto fs = detect(b);

    // the particles within dx of the circle are on the surface
    label missed = 0, wrong = 0, outer = 0;
    for (label i = 0; i < b.ps.nOwned; ++i)
    {
        const double r = std::hypot(b.ps.x[i][0] - 0.25, b.ps.x[i][1] - 0.25);
        if (rc - r < 0.5*b.dx)
        {
            ++outer;
            missed += !fs.surface[i];
            // the normal is radial within 30 degrees
            const double c =
                (fs.normal[i][0]*(b.ps.x[i][0] - 0.25)
               + fs.normal[i][1]*(b.ps.x[i][1] - 0.25))/r;
            EXPECT_GT(c, std::cos(M_PI/6)) << "radial normal at r = " << r;
        }
        if (rc - r > b.R) wrong += fs.surface[i];
    }
    EXPECT_GT(outer, 20);
    EXPECT_EQ(missed, 0);
    EXPECT_EQ(wrong, 0);
}


// ************************************************************************* //
