/*---------------------------------------------------------------------------*\
Description
    adamiWall::prePassTerm in the solver's pre-pass (evaluatePasses with
    rates off; walls { type adami; } from the selector), wendlandC2: a
    hydrostatic column on a bottom wall of five rows (periodic along x, z;
    free surface at the top), rho = rho0 in the fluid, p_f = rho0 g.(x_f -
    x_top), fluid velocity U0, walls at rest, g = -9.81 e_y.  The
    extrapolation sum_f W_wf [p_f + rho_f g.(x_w - x_f)]/sum_f W_wf is then
    rho0 g.(x_w - x_top) for every wall particle with fluid in its support:
      - p_w = rho0 g.(x_w - x_top) within 1e-10 rho0 |g| H (H the column
        height), rho_w = eos density(p_w) within 1e-12 rho0, V_w = m/rho_w,
        no-slip Uw_w = 2 u_w - U0 = -U0 within 1e-12 |U0|;
      - a wall particle with no fluid within its support: p_b, rho0 and
        Uw = u_w;
      - the fluid particles within the support of a wall particle, and only
        those, are flagged for the guard (nearWall).
    2D (h/dx 2) and 3D (h/dx 1.3).

    velocityExtrapolation mirror (adamiWall::mirrorVelocity): the same
    column in a linear shear u = u_w + gamma (y - y_s) e_x (y_s the wall
    surface, half a spacing above the top wall row; u_w the wall's own
    velocity), so that the no-slip ghost velocity is the profile's linear
    continuation, Uw_w = u_w + gamma (y_w - y_s) e_x, to 1e-10 gamma dx for
    every wall particle with fluid in its support.  Shepard's extrapolation
    misses it by O(gamma dx) (checked, so that the test can fail).

    The wall guard (adamiWall::guard): fluid particles pushed into the
    bottom wall come back to its surface with no velocity into it, along
    both of its paths (gathered lists, and the scan of the cells for
    points moved since the cell list was built), which agree to 1e-12.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "pairTermTestHelpers.H"

using namespace sphTest;

namespace
{

template<int D>
std::array<int, D> columnSize();
template<> std::array<int, 2> columnSize<2>() { return {{16, 20}}; }
template<> std::array<int, 3> columnSize<3>() { return {{8, 14, 8}}; }


template<int D>
void checkAdami(const double hdx)
{
    const double rho0 = 1000, gravity = 9.81;
    const int nWall = 5;
    modelEntries e;
    e.walls = "type adami;";
    const caseModels models(e, rho0);
    termLattice<D> L("wendlandC2", hdx, columnSize<D>(), 0.01, slabPeriodic<D>(), rho0, 20);
    L.g[1] = -gravity;
    const double yWall = nWall*L.dx;
    const double yTop = L.length(1);
    const double H = yTop - yWall;
    Vec<D> U0 = Vec<D>::zero();
    U0[0] = 0.3;
    if (D == 3) U0[D - 1] = -0.2;

    particleSet<D>& ps = L.ps;
    for (label i = 0; i < ps.nOwned; ++i)
    {
        const bool wall = ps.x[i][1] < yWall;
        ps.type[i] = wall ? wallParticle : fluidParticle;
        ps.rho[i] = rho0;
        ps.p[i] = wall ? -1.0 : rho0*L.g[1]*(ps.x[i][1] - yTop);
        ps.U[i] = wall ? Vec<D>::zero() : U0;
    }
    L.passes(models, false);

    const auto& walls =
        dynamic_cast<const wallBoundaries::adamiWall&>(models.walls());
    const std::vector<std::uint8_t>& near = walls.nearWall();
    ASSERT_EQ(label(near.size()), ps.nOwned);
    const std::vector<double>& V = ps.scalarField("V");

    label nWet = 0, nDry = 0;
    double maxErr = 0;
    limitedChecks lim;
    for (label i = 0; i < ps.nOwned; ++i)
    {
        // Fluid within the support of i (fluid rows start at y = yWall +
        // dx/2; the lattice is uniform along x, z)
        double dMin = HUGE_VAL;
        for (label j = 0; j < ps.size(); ++j)
        {
            if (ps.type[j] != ps.type[i])
            {
                dMin = std::min(dMin, mag(ps.x[j] - ps.x[i]));
            }
        }
        const bool inSupport = dMin < L.R*(1 - 1e-9);
        lim([&]
        {
            if (ps.type[i] == fluidParticle)
            {
                EXPECT_EQ(bool(near[i]), inSupport)
                    << D << "D nearWall flag of the fluid particle at y = "
                    << ps.x[i][1] << " (wall within its support: "
                    << inSupport << ")";
                return;
            }
            if (inSupport)
            {
                ++nWet;
                const double pw = rho0*L.g[1]*(ps.x[i][1] - yTop);
                maxErr = std::max(maxErr, std::abs(ps.p[i] - pw)/(rho0*gravity*H));
                EXPECT_NEAR(ps.p[i], pw, 1e-10*rho0*gravity*H)
                    << D << "D Adami wall pressure at y = " << ps.x[i][1]
                    << ": rho0 g.(x_w - x_top) within 1e-10 rho0 |g| H";
                EXPECT_NEAR(ps.rho[i], models.eos->density(pw), 1e-12*rho0)
                    << D << "D Adami wall density";
                EXPECT_NEAR(V[i], ps.m[i]/ps.rho[i], 1e-12*V[i])
                    << D << "D Adami wall volume";
                EXPECT_LT(mag(ps.Uw[i] + U0), 1e-12*mag(U0))
                    << D << "D Adami no-slip wall velocity: -U0 within 1e-12";
            }
            else
            {
                ++nDry;
                EXPECT_EQ(ps.p[i], models.eos->backgroundPressure())
                    << D << "D wall with no fluid in its support: p_b";
                EXPECT_EQ(ps.rho[i], rho0) << D << "D wall with no fluid: rho0";
                EXPECT_LT(mag(ps.Uw[i] - ps.U[i]), 1e-15)
                    << D << "D wall with no fluid: Uw = u_w";
            }
        });
    }
    EXPECT_GT(nWet, 0);
    EXPECT_GT(nDry, 0);
    std::printf
    (
        "    [Adami %dD h/dx %.1f] %ld wall particles with fluid, %ld without;"
        " max |p_w - p_hydrostatic|/(rho0 g H) %.2e\n",
        D, hdx, long(nWet), long(nDry), maxErr
    );
}


template<int D>
void checkMirror(const double hdx)
{
    const double rho0 = 1000;
    const int nWall = 5;
    double shepardErr = 0;
    for (const bool mirror : {true, false})
    {
        modelEntries e;
        e.walls = mirror
          ? "type adami; velocityExtrapolation mirror;"
          : "type adami;";
        const caseModels models(e, rho0);
        termLattice<D> L
        (
            "wendlandC2", hdx, columnSize<D>(), 0.01, slabPeriodic<D>(), rho0, 20
        );
        const double yWall = nWall*L.dx;
        const double gamma = 3.0;
        Vec<D> uw = Vec<D>::zero();
        uw[0] = 0.2;
        if (D == 3) uw[D - 1] = -0.1;

        particleSet<D>& ps = L.ps;
        auto profile = [&](const double y)
        {
            Vec<D> u = uw;
            u[0] += gamma*(y - yWall);
            return u;
        };
        for (label i = 0; i < ps.nOwned; ++i)
        {
            const bool wall = ps.x[i][1] < yWall;
            ps.type[i] = wall ? wallParticle : fluidParticle;
            ps.rho[i] = rho0;
            ps.p[i] = 0;
            ps.U[i] = wall ? uw : profile(ps.x[i][1]);
        }
        L.passes(models, false);

        label nWet = 0;
        double maxErr = 0;
        limitedChecks lim;
        for (label i = 0; i < ps.nOwned; ++i)
        {
            if (ps.type[i] != wallParticle) continue;
            // Fluid within the support of i (the first fluid row is half a
            // spacing above the surface)
            if (yWall + 0.5*L.dx - ps.x[i][1] > L.R*(1 - 1e-9)) continue;
            ++nWet;
            const double err =
                mag(ps.Uw[i] - profile(ps.x[i][1]))/(gamma*L.dx);
            maxErr = std::max(maxErr, err);
            if (!mirror) continue;
            lim([&]
            {
                EXPECT_LT(err, 1e-10)
                    << D << "D mirror no-slip wall velocity at y = "
                    << ps.x[i][1] << ": the shear profile's continuation";
            });
        }
        EXPECT_GT(nWet, 0);
        if (!mirror) shepardErr = maxErr;
        std::printf
        (
            "    [Adami %s %dD h/dx %.1f] %ld wall particles with fluid;"
            " max |Uw - continued profile|/(gamma dx) %.2e\n",
            mirror ? "mirror" : "shepard", D, hdx, long(nWet), maxErr
        );
    }
    EXPECT_GT(shepardErr, 0.05)
        << D << "D Shepard's extrapolation misses the continued profile";
}


//- The wall guard (adamiWall::guard) on the column: every other particle
//  of the first fluid row pushed 0.3 dx into the wall, moving into it at
//  0.5 m/s, must come back to the wall surface y_s = yWall with no
//  velocity into the wall, the rest unchanged.  Once with the cell list
//  built on the pushed positions (cellList::unmoved: the guard takes the
//  gathered lists) and once with the list built before the push (moved
//  points: the guard scans the cells); both must agree to 1e-12.
template<int D>
void checkGuard(const double hdx)
{
    const double rho0 = 1000;
    const int nWall = 5;
    modelEntries e;
    e.walls = "type adami;";
    const caseModels models(e, rho0);
    termLattice<D> L("wendlandC2", hdx, columnSize<D>(), 0.01, slabPeriodic<D>(), rho0, 20);
    const double yWall = nWall*L.dx;
    particleSet<D>& ps = L.ps;
    for (label i = 0; i < ps.nOwned; ++i)
    {
        ps.type[i] = ps.x[i][1] < yWall ? wallParticle : fluidParticle;
        ps.rho[i] = rho0;
        ps.p[i] = 0;
        ps.U[i] = Vec<D>::zero();
        ps.U[i][0] = 0.1;
    }
    L.passes(models, false);
    const auto& walls =
        dynamic_cast<const wallBoundaries::adamiWall&>(models.walls());
    const cellList<D> before = L.cells;

    std::vector<label> pushed;
    for (label i = 0; i < ps.nOwned; ++i)
    {
        const bool firstRow = std::abs(ps.x[i][1] - (yWall + 0.5*L.dx)) < 1e-9;
        if (ps.type[i] == fluidParticle && firstRow && (i % 2 == 0))
        {
            ps.x[i][1] -= 0.8*L.dx;
            ps.U[i][1] = -0.5;
            pushed.push_back(i);
        }
    }
    ASSERT_GT(pushed.size(), 3u);
    ps.updateHalos();
    const particleSet<D> start(ps);

    std::vector<particleSet<D>> result;
    for (const bool rebuilt : {true, false})
    {
        ps = start;
        cellList<D> cells = before;
        if (rebuilt) cells.build(ps.x, ps.size(), L.R);
        EXPECT_EQ(cells.unmoved(ps.x), rebuilt) << D << "D cellList::unmoved";
        const label count0 = walls.guardCorrections();
        L.withKernel
        (
            [&](const auto& kern)
            {
                kern.visit
                (
                    [&](const auto& K) { walls.guard(K, ps, cells, L.dx); }
                );
            }
        );
        EXPECT_EQ(walls.guardCorrections() - count0, label(pushed.size()))
            << D << "D guard corrections (rebuilt " << rebuilt << ")";
        for (const label i : pushed)
        {
            EXPECT_NEAR(ps.x[i][1], yWall, 1e-9*L.dx)
                << D << "D guarded particle " << i << " back at the surface";
            EXPECT_GE(ps.U[i][1], -1e-12) << D << "D no velocity into the wall";
            EXPECT_NEAR(ps.U[i][0], 0.1, 1e-9) << D << "D tangential velocity kept";
        }
        label changed = 0;
        for (label i = 0; i < ps.nOwned; ++i)
        {
            const bool was = std::find(pushed.begin(), pushed.end(), i) != pushed.end();
            if (!was) changed += mag(ps.x[i] - start.x[i]) > 0;
        }
        EXPECT_EQ(changed, 0) << D << "D particles not pushed stay";
        result.push_back(ps);
    }
    double maxDiff = 0;
    for (label i = 0; i < ps.nOwned; ++i)
    {
        maxDiff = std::max(maxDiff, mag(result[0].x[i] - result[1].x[i])/L.dx);
        maxDiff = std::max(maxDiff, mag(result[0].U[i] - result[1].U[i]));
    }
    EXPECT_LT(maxDiff, 1e-12)
        << D << "D guard with gathered lists against the scan of the cells";
}

} // End anonymous namespace


TEST(adamiWallTerm, guardBringsParticlesBack2D)
{
    checkGuard<2>(2.0);
}

TEST(adamiWallTerm, guardBringsParticlesBack3D)
{
    checkGuard<3>(1.3);
}

TEST(adamiWallTerm, hydrostaticWallPressure2D)
{
    checkAdami<2>(2.0);
}

TEST(adamiWallTerm, hydrostaticWallPressure3D)
{
    checkAdami<3>(1.3);
}

TEST(adamiWallTerm, mirrorShearProfile2D)
{
    checkMirror<2>(2.0);
    checkMirror<2>(3.0);
}

TEST(adamiWallTerm, mirrorShearProfile3D)
{
    checkMirror<3>(1.3);
}


// ************************************************************************* //
