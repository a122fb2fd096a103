/*---------------------------------------------------------------------------*\
Description
    Free-surface detection (Marrone et al. 2010) on lattices with known
    surfaces: a slab with a plane free face (periodic along it), a free
    square block (faces and corners) and a disk.  The outermost layer must
    be flagged, particles deeper than the kernel support must not, and the
    normals at a plane face must point out of the fluid.

\*---------------------------------------------------------------------------*/

#include "sphTestHelpers.H"
#include "freeSurfaceDetection.H"
#include <functional>

using namespace Foam;
using namespace Foam::SPH;
using namespace sphTest;

namespace
{

template<int D>
void checkFlags
(
    const particleSet<D>& ps,
    const freeSurfaceResult<D>& fs,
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


TEST(freeSurface, planeFace)
{
    for (const double hdx : {1.3, 2.0})
    {
        // periodic in x, free faces at y = 0 and y = top
        latticeBlock<2> b("wendlandC2", hdx, {40, 24}, 0.01, {true, false});
        const auto fs = detectFreeSurface(b.ps, b.cells, b.kern(), b.h);
        const double top = 24*0.01;
        checkFlags<2>
        (
            b.ps, fs,
            [&](const Vec<2>& x) { return std::min(x[1], top - x[1]); },
            b.dx, b.R, "plane face"
        );
        for (label i = 0; i < b.ps.nOwned; ++i)
        {
            if (top - b.ps.x[i][1] < 0.75*b.dx)
            {
                EXPECT_GT(fs.normal[i][1], 0.99) << "normal at the top face";
                EXPECT_LT(fs.lambda[i], 0.75) << "lambda at the top face";
            }
            if (std::min(b.ps.x[i][1], top - b.ps.x[i][1]) > b.R)
            {
                EXPECT_NEAR(fs.lambda[i], 1.0, 0.03) << "interior lambda";
            }
        }
    }
}


TEST(freeSurface, squareBlockWithCorners)
{
    latticeBlock<2> b("wendlandC2", 2.0, {30, 30}, 0.01);
    const auto fs = detectFreeSurface(b.ps, b.cells, b.kern(), b.h);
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


TEST(freeSurface, disk)
{
    // lattice points inside a circle of radius 0.2 centred at (0.25, 0.25)
    latticeBlock<2> b("wendlandC2", 2.0, {50, 50}, 0.01);
    const double rc = 0.2;
    std::vector<bool> keep(b.ps.nOwned);
    for (label i = 0; i < b.ps.nOwned; ++i)
    {
        keep[i] = std::hypot(b.ps.x[i][0] - 0.25, b.ps.x[i][1] - 0.25) < rc;
    }
    b.ps.compact(keep);
    b.cells.build(b.ps.x, b.ps.size(), b.R);
    const auto fs = detectFreeSurface(b.ps, b.cells, b.kern(), b.h);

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
