/*---------------------------------------------------------------------------*\
Description
    The scheme options for internal and viscous free-surface flows in the
    solver's passes (evaluatePasses, models from their selectors), wendlandC2
    h/dx 2, 2D and 3D (measured values in brackets):
      - consistent shifting (shifting { type fickian; consistent yes; },
        shiftCorrectionTerm, particleShifting::displace): on a block with
        free faces, u = G x (G non-symmetric), rho = rho0 + b.x and m = rho
        dx^D (V = dx^D): in the interior (whole support inside)
        shiftGradU<k> is row k of G M and shiftGradRho is M b to 1e-10 (M
        the lattice moment, latticeSums), so G and b within 5e-3 of max
        |G_kl|, max |b_l| (|M - I| 8.0e-4 2D, 5.9e-4 3D); on the lattice
        jittered by up to 0.05 dx, one shift of at most 0.03 dx in the
        interior (more than a support and the jitter from every face):
        there u = G x_new within 0.1 |G dr| (2.1e-2 2D, 3.6e-2 3D) and rho =
        rho0 + b.x_new within 0.1 |b| |dr| (1.9e-2, 8.7e-3), while without
        'consistent' u and rho are unchanged, the error |G dr| and |b.dr|
        (1e-9 relative) and no gradient fields are formed;
      - transportVelocity shifting: backgroundPressure(rho0, c0) = rho0 c0^2
        by default (the entry when given), consistent by default; on a
        regular periodic lattice |dr| < 1e-6 dx (< 1e-16 dx); on the periodic
        lattice jittered by up to 0.1 dx, 8 shifts (dt = 0.25 h/c0, passes
        between) each lower the variance of Gamma, to below 0.5 of the
        initial one (0.13 2D, 0.11 3D);
      - densityEquation summation (schemeModels::summationDensity): on a
        block with m = rho0 dx^D (rho set to 1.01 rho0 before), interior rho
        = rho0 Gamma_lattice (latticeSums, 1e-12 relative) and so rho0
        within the kernel-sum error latticeTolerance::gamma 2e-3 (1.2e-3 2D,
        5.5e-4 3D); below 0.9 rho0 at a corner (the truncated sum); p =
        eos.pressure(rho) and V = m/rho for every fluid particle; dRhodt = 0
        for every fluid particle under a compression whose continuity
        dRhodt is not;
      - monaghanCleary viscosity: zero for a rigid rotation u = omega x
        (x - c) on a block, 1e-10 of the mean |a| of a compression at the
        same velocity gradient (as the artificial-viscosity test; 2e-15);
        u = ((y - c)^2, 0) on a slab (periodic along x, z), h/dx 2 and 3:
        interior a_x/nu equals the lattice sum -2 (D + 2) sum x^2 y^2
        F/(r^2 + eta^2) V to 1e-9 (its continuous value is 2) and a_y, a_z
        < 1e-8 2 nu; a_x = 2 nu within 5e-2 relative at h/dx 2 (4.1e-2 2D,
        1.9e-2 3D: the lattice's fourth moment x^2 y^2 is anisotropic, so
        the laminar (Morris) test's 6e-3 does not hold for this form), the
        error smaller at h/dx 3 (9.0e-3, 2.8e-3).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "pairTermTestHelpers.H"
#include "transportVelocityShifting.H"

using namespace sphTest;

namespace
{

template<int D>
std::array<int, D> blockSize();
template<> std::array<int, 2> blockSize<2>() { return {{20, 18}}; }
template<> std::array<int, 3> blockSize<3>() { return {{13, 12, 13}}; }

template<int D>
std::array<int, D> slabSize();
template<> std::array<int, 2> slabSize<2>() { return {{16, 22}}; }
template<> std::array<int, 3> slabSize<3>() { return {{14, 18, 14}}; }

template<int D>
std::array<int, D> boxSize();
template<> std::array<int, 2> boxSize<2>() { return {{16, 16}}; }
template<> std::array<int, 3> boxSize<3>() { return {{10, 10, 10}}; }


template<int D>
std::array<bool, D> allPeriodic()
{
    std::array<bool, D> p;
    for (int d = 0; d < D; ++d) p[d] = true;
    return p;
}


// * * * * * * * * * * * * * Consistent shifting  * * * * * * * * * * * * * //

//- The non-symmetric velocity gradient G (its D x D block) and the density
//  gradient b [kg/m^4] (rho varies by 1 % over the block)
const double Gfull[3][3] =
{
    {0.7, -1.3, 0.4},
    {2.1, 0.3, -0.9},
    {-0.5, 1.1, -0.6}
};
const double bfull[3] = {40, -25, 15};


template<int D>
Vec<D> Gtimes(const Vec<D>& x)
{
    Vec<D> u;
    for (int k = 0; k < D; ++k)
    {
        u[k] = 0;
        for (int l = 0; l < D; ++l) u[k] += Gfull[k][l]*x[l];
    }
    return u;
}


template<int D>
Vec<D> bVec()
{
    Vec<D> b;
    for (int d = 0; d < D; ++d) b[d] = bfull[d];
    return b;
}


//- u = G x, rho = rho0 + b.x and m = rho dx^D (so that V = m/rho = dx^D,
//  the lattice's volume) on every entry (a block: no halos)
template<int D>
void setLinearFields(termLattice<D>& L)
{
    const Vec<D> b = bVec<D>();
    const double VL = std::pow(L.dx, D);
    for (label i = 0; i < L.ps.size(); ++i)
    {
        L.ps.U[i] = Gtimes<D>(L.ps.x[i]);
        L.ps.rho[i] = L.rho0 + dot(b, L.ps.x[i]);
        L.ps.m[i] = L.ps.rho[i]*VL;
    }
}


template<int D>
void checkConsistentShift()
{
    modelEntries ec, en;
    ec.shifting = "type fickian; consistent yes;";
    en.shifting = "type fickian;";
    const caseModels consistent(ec), plain(en);
    ASSERT_TRUE(consistent.shifting->consistent());
    ASSERT_FALSE(plain.shifting->consistent());

    const Vec<D> b = bVec<D>();
    double Gmax = 0, bmax = 0;
    for (int k = 0; k < D; ++k)
    {
        bmax = std::max(bmax, std::abs(b[k]));
        for (int l = 0; l < D; ++l) Gmax = std::max(Gmax, std::abs(Gfull[k][l]));
    }

    // 1. The gradients on the regular lattice
    {
        termLattice<D> L("wendlandC2", 2.0, blockSize<D>(), 0.01);
        setLinearFields(L);
        L.passes(consistent);
        ASSERT_TRUE(L.ps.hasVector("shiftGradRho"));
        const std::vector<Vec<D>>& gRho = L.ps.vectorField("shiftGradRho");
        // The lattice moment M (latticeSums): the sums are G M and M b
        const latticeSums<D> sums(*L.kern, L.h, L.dx);
        double errU = 0, errRho = 0, errM = 0;
        label n = 0;
        limitedChecks lim;
        for (label i = 0; i < L.ps.nOwned; ++i)
        {
            if (!L.fullSupport(i)) continue;
            ++n;
            for (int k = 0; k < D; ++k)
            {
                const Vec<D>& gU = L.ps.vectorField(shiftGradUName(k))[i];
                for (int l = 0; l < D; ++l)
                {
                    double GM = 0;
                    for (int q = 0; q < D; ++q) GM += Gfull[k][q]*sums.M(q, l);
                    errU = std::max(errU, std::abs(gU[l] - Gfull[k][l])/Gmax);
                    errM = std::max(errM, std::abs(gU[l] - GM)/Gmax);
                    lim([&]
                    {
                        EXPECT_NEAR(gU[l], GM, 1e-10*Gmax)
                            << D << "D shiftGradU" << k << "[" << l << "] of"
                            << " u = G x in the interior: (G M)_kl";
                        EXPECT_NEAR(gU[l], Gfull[k][l], 5e-3*Gmax)
                            << D << "D shiftGradU" << k << "[" << l << "] of"
                            << " u = G x in the interior (5e-3 max |G|)";
                    });
                }
            }
            for (int l = 0; l < D; ++l)
            {
                double Mb = 0;
                for (int q = 0; q < D; ++q) Mb += sums.M(l, q)*b[q];
                errRho = std::max(errRho, std::abs(gRho[i][l] - b[l])/bmax);
                errM = std::max(errM, std::abs(gRho[i][l] - Mb)/bmax);
                lim([&]
                {
                    EXPECT_NEAR(gRho[i][l], Mb, 1e-10*bmax)
                        << D << "D shiftGradRho[" << l << "] of rho = rho0 + b.x"
                        << " in the interior: (M b)_l";
                    EXPECT_NEAR(gRho[i][l], b[l], 5e-3*bmax)
                        << D << "D shiftGradRho[" << l << "] of rho = rho0 + b.x"
                        << " in the interior (5e-3 max |b|)";
                });
            }
        }
        ASSERT_GT(n, 0);
        std::printf
        (
            "    [consistent shift %dD] regular lattice, %d interior:"
            " max |grad u - G|/max|G| %.2e, max |grad rho - b|/max|b| %.2e"
            " (|M - I| %.2e; against G M, M b: %.1e)\n",
            D, int(n), errU, errRho, sums.momentError(), errM
        );
    }

    // 2. The shift on the jittered lattice, with and without the correction
    termLattice<D> Lc("wendlandC2", 2.0, blockSize<D>(), 0.01);
    termLattice<D> Ln("wendlandC2", 2.0, blockSize<D>(), 0.01);
    const double amp = 0.05;
    Lc.jitter(amp, 11);
    Ln.jitter(amp, 11);
    setLinearFields(Lc);
    setLinearFields(Ln);
    Lc.passes(consistent);
    Ln.passes(plain);
    EXPECT_FALSE(Ln.ps.hasVector("shiftGradU0"))
        << "the gradients are formed without 'consistent'";

    // Interior: more than a support (and the jitter) from every face
    std::vector<bool> interior(Lc.ps.nOwned);
    for (label i = 0; i < Lc.ps.nOwned; ++i)
    {
        interior[i] = Lc.faceDistance(i) > Lc.R + amp*Lc.dx;
    }

    // dt for a largest interior shift of 0.03 dx (maxShift 0.1 dx does not
    // cap it there)
    const std::vector<Vec<D>>& gG = Lc.ps.vectorField("gradGamma");
    const std::vector<double>& Gam = Lc.ps.scalarField("Gamma");
    double gmax = 0;
    for (label i = 0; i < Lc.ps.nOwned; ++i)
    {
        if (interior[i])
        {
            EXPECT_GT(Gam[i], consistent.shifting->gammaInterior());
            gmax = std::max(gmax, mag(gG[i]));
        }
    }
    ASSERT_GT(gmax, 0.0) << "grad Gamma of the jittered lattice";
    const double Umax = 1.0;
    const double dt =
        0.03*Lc.dx/(consistent.shifting->A()*Lc.h*Umax*gmax);
    const shiftingStep step{dt, Lc.h, Lc.dx, Umax, Lc.rho0, Lc.c0};

    const std::vector<Vec<D>> x0(Lc.ps.x.begin(), Lc.ps.x.begin() + Lc.ps.nOwned);
    consistent.shifting->shift(Lc.ps, step);
    plain.shifting->shift(Ln.ps, step);

    double maxRatioU = 0, maxRatioRho = 0, minRatioPlain = HUGE_VAL;
    double maxDevPlain = 0, maxShift = 0, sumErrRho = 0, sumRefRho = 0;
    double sumErrRhoPlain = 0;
    label n = 0;
    limitedChecks lim;
    for (label i = 0; i < Lc.ps.nOwned; ++i)
    {
        if (!interior[i]) continue;
        ++n;
        const Vec<D> dr = Lc.ps.x[i] - x0[i];
        const Vec<D> drn = Ln.ps.x[i] - x0[i];
        ASSERT_LT(mag(dr - drn), 1e-12*Lc.dx) << "the same shift both ways";
        maxShift = std::max(maxShift, mag(dr)/Lc.dx);
        const double refU = mag(Gtimes<D>(dr));
        const double refRho = mag(b)*mag(dr);
        const double rhoExact = Lc.rho0 + dot(b, Lc.ps.x[i]);

        const double errU = mag(Lc.ps.U[i] - Gtimes<D>(Lc.ps.x[i]));
        const double errRho = std::abs(Lc.ps.rho[i] - rhoExact);
        const double errUPlain = mag(Ln.ps.U[i] - Gtimes<D>(Ln.ps.x[i]));
        const double errRhoPlain =
            std::abs(Ln.ps.rho[i] - (Ln.rho0 + dot(b, Ln.ps.x[i])));
        if (refU > 0)
        {
            maxRatioU = std::max(maxRatioU, errU/refU);
            minRatioPlain = std::min(minRatioPlain, errUPlain/refU);
            maxDevPlain = std::max(maxDevPlain, std::abs(errUPlain - refU)/refU);
        }
        if (refRho > 0) maxRatioRho = std::max(maxRatioRho, errRho/refRho);
        sumErrRho += errRho;
        sumErrRhoPlain += errRhoPlain;
        sumRefRho += std::abs(dot(b, dr));
        lim([&]
        {
            EXPECT_LT(errU, 0.1*refU)
                << D << "D consistent shift: |u - G x_new| within 0.1 |G dr|";
            EXPECT_LT(errRho, 0.1*refRho)
                << D << "D consistent shift: |rho - rho0 - b.x_new| within"
                << " 0.1 |b| |dr|";
            EXPECT_NEAR(errUPlain, refU, 1e-9*refU)
                << D << "D shift without 'consistent': u unchanged, error"
                << " |G dr|";
            EXPECT_NEAR
            (
                errRhoPlain, std::abs(dot(b, dr)),
                1e-9*refRho + 1e-12*Lc.rho0
            )
                << D << "D shift without 'consistent': rho unchanged, error"
                << " |b.dr|";
        });
    }
    ASSERT_GT(n, 0);
    EXPECT_GT(maxShift, 0.01) << "the shift moves the interior particles";
    EXPECT_LT(maxShift, 0.03 + 1e-9);
    EXPECT_LT(sumErrRho, 0.1*sumRefRho)
        << D << "D consistent shift: sum |rho error| within 0.1 sum |b.dr|";
    EXPECT_NEAR(sumErrRhoPlain, sumRefRho, 1e-6*sumRefRho);
    std::printf
    (
        "    [consistent shift %dD] jitter %.2f dx, %d interior, max |dr|"
        " %.4f dx: consistent max |u err|/|G dr| %.3e, max |rho err|/(|b||dr|)"
        " %.3e, sum |rho err|/sum |b.dr| %.3e; plain |u err|/|G dr| min %.6f"
        " (dev %.1e), sum |rho err|/sum |b.dr| %.6f\n",
        D, amp, int(n), maxShift, maxRatioU, maxRatioRho,
        sumErrRho/sumRefRho, minRatioPlain, maxDevPlain,
        sumErrRhoPlain/sumRefRho
    );
}


// * * * * * * * * * * * * transportVelocity shifting  * * * * * * * * * * * //

//- The periodic box of a lattice block
template<int D>
periodicBox<D> boxOf(const latticeBlock<D>& L)
{
    periodicBox<D> box;
    for (int d = 0; d < D; ++d)
    {
        box.lo[d] = 0;
        box.hi[d] = L.length(d);
        box.periodic[d] = L.periodic[d];
    }
    return box;
}


//- After owned particles moved: wrapped into the box, halos and cells
//  rebuilt
template<int D>
void rehalo(termLattice<D>& L)
{
    const periodicBox<D> box(boxOf(L));
    wrapPeriodic(L.ps, box);
    makePeriodicHalos(L.ps, box, L.R);
    L.cells.build(L.ps.x, L.ps.size(), L.R);
}


//- Variance of Gamma over the owned particles
template<int D>
double gammaVariance(const particleSet<D>& ps)
{
    const std::vector<double>& G = ps.scalarField("Gamma");
    double mean = 0;
    for (label i = 0; i < ps.nOwned; ++i) mean += G[i];
    mean /= ps.nOwned;
    double var = 0;
    for (label i = 0; i < ps.nOwned; ++i) var += sqr(G[i] - mean);
    return var/ps.nOwned;
}


template<int D>
void checkTransportVelocity()
{
    modelEntries e;
    e.shifting = "type transportVelocity;";
    const caseModels models(e);
    termLattice<D> L("wendlandC2", 2.0, boxSize<D>(), 0.01, allPeriodic<D>());
    const double dt = 0.25*L.h/L.c0;
    const shiftingStep step{dt, L.h, L.dx, 0.0, L.rho0, L.c0};

    // Regular lattice: no shift
    L.passes(models);
    std::vector<Vec<D>> x0(L.ps.x.begin(), L.ps.x.begin() + L.ps.nOwned);
    models.shifting->shift(L.ps, step);
    double maxReg = 0;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        maxReg = std::max(maxReg, mag(L.ps.x[i] - x0[i])/L.dx);
    }
    EXPECT_LT(maxReg, 1e-6)
        << D << "D transportVelocity shift on a regular lattice (1e-6 dx)";

    // Jittered lattice: the shifts regularise it
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(-0.1, 0.1);
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        for (int d = 0; d < D; ++d) L.ps.x[i][d] += u(gen)*L.dx;
    }
    rehalo(L);
    L.passes(models);
    const double var0 = gammaVariance(L.ps);
    ASSERT_GT(var0, 0.0);
    double var = var0, maxStep = 0;
    bool decreasing = true;
    const int nShift = 8;
    std::printf("    [transportVelocity %dD] var(Gamma)/var0:", D);
    for (int it = 0; it < nShift; ++it)
    {
        x0.assign(L.ps.x.begin(), L.ps.x.begin() + L.ps.nOwned);
        models.shifting->shift(L.ps, step);
        for (label i = 0; i < L.ps.nOwned; ++i)
        {
            maxStep = std::max(maxStep, mag(L.ps.x[i] - x0[i])/L.dx);
        }
        rehalo(L);
        L.passes(models);
        const double v = gammaVariance(L.ps);
        decreasing = decreasing && (v < var);
        var = v;
        std::printf(" %.3f", var/var0);
    }
    std::printf
    (
        " (var0 %.3e, regular max |dr| %.1e dx, jittered max |dr| %.4f dx)\n",
        var0, maxReg, maxStep
    );
    EXPECT_GT(maxStep, 1e-3) << "the shift moves the jittered particles";
    EXPECT_TRUE(decreasing)
        << D << "D transportVelocity: every shift lowers var(Gamma)";
    EXPECT_LT(var, 0.5*var0)
        << D << "D transportVelocity: " << nShift << " shifts lower var(Gamma)"
        << " below 0.5 of the jittered lattice's";
}


// * * * * * * * * * * * * * * Density summation  * * * * * * * * * * * * * //

template<int D>
void checkDensitySummation()
{
    modelEntries es, ec;
    es.summationDensity = true;
    const caseModels summation(es), continuity(ec);
    const double hdx = 2.0;
    termLattice<D> L("wendlandC2", hdx, blockSize<D>(), 0.01);
    const latticeTolerance tol("wendlandC2", hdx);
    const latticeSums<D> sums(*L.kern, L.h, L.dx);
    const Vec<D> c = centre(L);

    // A compression: the continuity equation's dRhodt is non-zero
    const auto set = [&]()
    {
        for (label i = 0; i < L.ps.size(); ++i)
        {
            L.ps.U[i] = -2.5*(L.ps.x[i] - c);
            L.ps.rho[i] = 1.01*L.rho0;
            L.ps.p[i] = 0;
        }
    };
    set();
    L.passes(continuity);
    double maxCont = 0;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        maxCont = std::max(maxCont, std::abs(L.dRhodt()[i]));
    }
    ASSERT_GT(maxCont, 0.0) << "dRhodt of a compression (continuity)";

    set();
    L.passes(summation);
    const std::vector<double>& V = L.ps.scalarField("V");
    double maxDev = 0, maxSums = 0, minRho = HUGE_VAL, maxDRhodt = 0;
    label n = 0;
    limitedChecks lim;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        ASSERT_EQ(L.ps.type[i], fluidParticle);
        const double rho = L.ps.rho[i];
        minRho = std::min(minRho, rho);
        maxDRhodt = std::max(maxDRhodt, std::abs(L.dRhodt()[i]));
        lim([&]
        {
            EXPECT_EQ(L.dRhodt()[i], 0.0)
                << D << "D summation: dRhodt of a fluid particle";
            EXPECT_NEAR
            (
                L.ps.p[i], summation.eos->pressure(rho),
                1e-12*L.rho0*sqr(L.c0)
            ) << D << "D summation: p = eos.pressure(rho)";
            EXPECT_NEAR(V[i], L.ps.m[i]/rho, 1e-14*V[i])
                << D << "D summation: V = m/rho";
        });
        if (!L.fullSupport(i)) continue;
        ++n;
        maxDev = std::max(maxDev, std::abs(rho/L.rho0 - 1));
        maxSums = std::max(maxSums, std::abs(rho/L.rho0 - sums.Gamma));
        lim([&]
        {
            EXPECT_NEAR(rho/L.rho0, sums.Gamma, 1e-12)
                << D << "D summation: interior rho = rho0 Gamma_lattice";
            EXPECT_NEAR(rho, L.rho0, tol.gamma*L.rho0)
                << D << "D summation: interior rho = rho0 within the"
                << " kernel-sum error " << tol.gamma;
        });
    }
    ASSERT_GT(n, 0);
    EXPECT_LT(minRho, 0.9*L.rho0)
        << D << "D summation: the truncated sum at a corner";
    std::printf
    (
        "    [summation %dD] %d interior: max |rho/rho0 - 1| %.3e (Gamma_lattice"
        " - 1 = %.3e, max |rho/rho0 - Gamma_lattice| %.1e), min rho/rho0"
        " %.3f; max |dRhodt| %.1e (continuity %.3e)\n",
        D, int(n), maxDev, sums.Gamma - 1, maxSums, minRho/L.rho0, maxDRhodt,
        maxCont
    );
}


// * * * * * * * * * * * * * monaghanCleary viscosity * * * * * * * * * * * //

template<int D>
void checkMonaghanClearyRotation()
{
    modelEntries e;
    e.viscosity = "type monaghanCleary; nu 1e-3;";
    const caseModels models(e);
    termLattice<D> L("wendlandC2", 2.0, blockSize<D>(), 0.01);
    const Vec<D> c = centre(L);
    const double omega = 2.5;

    for (label i = 0; i < L.ps.size(); ++i) L.ps.U[i] = -omega*(L.ps.x[i] - c);
    L.passes(models);
    double scale = 0;
    for (label i = 0; i < L.ps.nOwned; ++i) scale += mag(L.dUdt()[i]);
    scale /= L.ps.nOwned;
    ASSERT_GT(scale, 0.0) << "monaghanCleary viscosity of a compression";

    for (label i = 0; i < L.ps.size(); ++i) L.ps.U[i] = rotation<D>(L.ps.x[i] - c);
    L.passes(models);
    double maxRot = 0;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        maxRot = std::max(maxRot, mag(L.dUdt()[i]));
    }
    EXPECT_LT(maxRot, 1e-10*scale)
        << D << "D monaghanCleary viscosity of a rigid rotation (tolerance"
        << " 1e-10 of the compression's mean |a| " << scale << ")";
    std::printf
    (
        "    [monaghanCleary %dD] compression mean |a| %.3e, rotation max"
        " %.2e\n", D, scale, maxRot
    );
}


//- a_x/nu of the Monaghan-Cleary sum for u = ((y - c)^2, 0) on the
//  infinite regular lattice (V = dx^D, rho uniform: 2 m_j/(rho_i + rho_j)
//  = V), with the kernel's virtual functions:
//      -2 (D + 2) sum_{o != 0, r < R} x_o^2 y_o^2 F(r)/(r^2 + eta^2) V
//  (the first-order part of u_ij is odd and cancels).  2 for the continuous
//  kernel; on the lattice the fourth moment x^2 y^2 is anisotropic
template<int D>
double monaghanClearyLatticeSum(const kernel& k, const double h, const double dx)
{
    const double R = k.support(h);
    const double V = std::pow(dx, D);
    const double eta2 = viscosityModels::laminarViscosity::eta2OverH2*h*h;
    const int m = int(std::ceil(R/dx)) + 1;
    double S = 0;
    forEachLatticeOffset<D>(m, [&](const int o[3], const long o2)
    {
        const double r = dx*std::sqrt(double(o2));
        if (o2 == 0 || !(r < R)) return;
        const double F = k.dWdr(r, h)/r;
        S += sqr(o[0]*dx)*sqr(o[1]*dx)*F/(r*r + eta2)*V;
    });
    return -2.0*(D + 2)*S;
}


//- The interior a_x/nu for u = ((y - c)^2, 0) at h/dx: checked against
//  the lattice sum; returns the largest |a_x/nu - 2|
template<int D>
double monaghanClearyShear(const double hdx, const std::array<int, D>& nn)
{
    const double nu = 1e-3;
    modelEntries e;
    e.viscosity = "type monaghanCleary; nu 1e-3;";
    const caseModels models(e);
    termLattice<D> L("wendlandC2", hdx, nn, 0.01, slabPeriodic<D>());
    const double lattice = monaghanClearyLatticeSum<D>(*L.kern, L.h, L.dx);

    const double cy = 0.3*L.length(1) + 0.0123;
    for (label i = 0; i < L.ps.size(); ++i)
    {
        L.ps.U[i] = Vec<D>::zero();
        L.ps.U[i][0] = sqr(L.ps.x[i][1] - cy);
    }
    L.passes(models);
    limitedChecks lim;
    label n = 0;
    double maxErr = 0, maxLat = 0, maxCross = 0;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        if (!L.fullSupport(i)) continue;
        ++n;
        const Vec<D>& a = L.dUdt()[i];
        maxErr = std::max(maxErr, std::abs(a[0]/nu - 2.0));
        maxLat = std::max(maxLat, std::abs(a[0]/nu - lattice));
        for (int d = 1; d < D; ++d)
        {
            maxCross = std::max(maxCross, std::abs(a[d])/(2*nu));
        }
        lim([&]
        {
            EXPECT_NEAR(a[0]/nu, lattice, 1e-9*lattice)
                << D << "D h/dx " << hdx << " monaghanCleary viscosity of"
                << " ((y - c)^2, 0): a_x/nu = the lattice sum " << lattice;
            for (int d = 1; d < D; ++d)
            {
                EXPECT_LT(std::abs(a[d]), 1e-8*2*nu)
                    << D << "D monaghanCleary viscosity of ((y - c)^2, 0),"
                    << " component " << d;
            }
        });
    }
    EXPECT_GT(n, 0);
    std::printf
    (
        "    [monaghanCleary %dD h/dx %.1f] ((y - c)^2, 0): %d interior, max"
        " |a_x/nu - 2| %.3e (lattice sum %.6f, max |a_x/nu - lattice| %.1e),"
        " max |a_y,z|/(2 nu) %.1e\n",
        D, hdx, int(n), maxErr, lattice, maxLat, maxCross
    );
    return maxErr;
}


//- a_x = 2 nu in the interior to the lattice's fourth-moment error: within
//  5e-2 relative at h/dx 2 (measured 4.1e-2 in 2D, 1.9e-2 in 3D; Morris's
//  form, laminar, is within 6e-3: its error is the second moment's), and
//  smaller at h/dx 3 (the lattice error, not the operator's)
template<int D>
void checkMonaghanClearyLaplacian()
{
    const double nu = 1e-3;
    const double err2 = monaghanClearyShear<D>(2.0, slabSize<D>());
    const double err3 = monaghanClearyShear<D>(3.0, slabSize<D>());
    EXPECT_LT(err2, 5e-2*2)
        << D << "D monaghanCleary viscosity of ((y - c)^2, 0) at h/dx 2:"
        << " a_x = 2 nu within 5e-2 relative (" << 5e-2*2*nu << ")";
    EXPECT_LT(err3, err2)
        << D << "D monaghanCleary viscosity of ((y - c)^2, 0): the error"
        << " falls from h/dx 2 to 3";
}


//- pressureGradient difference on a jittered lattice with p = b + a.x: the
//  force does not depend on the level b; with the momentum kernel
//  correction it is exact (-grad p/rho = -a/rho) in the interior, where the
//  symmetric form with the same correction is not (it sees b); within a
//  support of the free faces (nearSurface) the symmetric form is kept
template<int D>
void checkPressureDifference()
{
    const double amp = 0.1;
    const double rho0 = 1000;
    const Vec<D> a = bVec<D>();
    const double magA = mag(a);

    // The accelerations of a model on the jittered lattice, p = level + a.x
    auto run = [&](const modelEntries& e, const double level, std::vector<int>* near)
    {
        termLattice<D> L("wendlandC2", 2.0, blockSize<D>(), 0.01);
        L.jitter(amp, 5);
        for (label i = 0; i < L.ps.size(); ++i)
        {
            L.ps.rho[i] = rho0;
            L.ps.m[i] = rho0*std::pow(L.dx, D);
            L.ps.p[i] = level + dot(a, L.ps.x[i]);
        }
        const caseModels models(e, rho0);
        L.passes(models);
        // Before the probe's loop, which writes the rates again
        std::vector<Vec<D>> acc(L.dUdt().begin(), L.dUdt().begin() + L.ps.nOwned);
        if (near)
        {
            std::vector<int> formed(L.ps.size());
            std::vector<double> lambda(L.ps.size());
            near->assign(L.ps.size(), 0);
            evaluationState<D> s(L.state());
            L.withKernel([&](const auto& K)
            {
                detail::rateLoop<D>
                (
                    K, s, L.cells, renormalisationTerm<D>(s, true),
                    renormalisationProbe<D>{near->data(), lambda.data(), formed.data()}
                );
            });
        }
        std::vector<int> interior(L.ps.nOwned);
        for (label i = 0; i < L.ps.nOwned; ++i)
        {
            interior[i] = L.faceDistance(i) > L.R + amp*L.dx;
        }
        return std::make_pair(acc, interior);
    };

    modelEntries diff, diffKC, symKC, sym;
    diff.pressureDifference = diffKC.pressureDifference = true;
    diffKC.kgcMomentum = symKC.kgcMomentum = true;
    const double level = 5e4;       // against |a| L ~ 1
    std::vector<int> near;
    const auto d0 = run(diff, 0, nullptr);
    const auto d1 = run(diff, level, &near);
    const auto dk = run(diffKC, level, nullptr);
    const auto sk = run(symKC, level, nullptr);
    const auto s1 = run(sym, level, nullptr);

    const std::vector<int>& interior = d1.second;
    double maxLevel = 0, maxKC = 0, maxSymKC = 0, maxSurface = 0;
    label nInt = 0, nNear = 0;
    // The symmetric form's sums are taken in SIMD lanes (another order
    // than the difference form's one-by-one loop): the same to round-off
    // of the largest acceleration there
    double scaleNear = 0;
    for (std::size_t i = 0; i < interior.size(); ++i)
    {
        if (near[i]) scaleNear = std::max(scaleNear, mag(s1.first[i]));
    }
    limitedChecks lim;
    for (std::size_t i = 0; i < interior.size(); ++i)
    {
        if (near[i])
        {
            ++nNear;
            maxSurface = std::max(maxSurface, mag(d1.first[i] - s1.first[i]));
            lim([&]
            {
                EXPECT_LE(mag(d1.first[i] - s1.first[i]), 1e-14*scaleNear)
                    << D << "D near the free faces the symmetric form is kept";
            });
            continue;
        }
        if (!interior[i]) continue;
        ++nInt;
        Vec<D> exact;
        for (int d = 0; d < D; ++d) exact[d] = -a[d]/rho0;
        const double dl = mag(d1.first[i] - d0.first[i])*rho0/magA;
        const double ek = mag(dk.first[i] - exact)*rho0/magA;
        maxLevel = std::max(maxLevel, dl);
        maxKC = std::max(maxKC, ek);
        maxSymKC = std::max(maxSymKC, mag(sk.first[i] - exact)*rho0/magA);
        lim([&]
        {
            EXPECT_LT(dl, 1e-7) << D << "D difference form: the pressure level"
                << " changes the force";
            EXPECT_LT(ek, 1e-7) << D << "D difference form with the kernel"
                << " correction: not exact for linear p";
        });
    }
    ASSERT_GT(nInt, 0);
    ASSERT_GT(nNear, 0);
    EXPECT_GT(maxSymKC, 1e-2)
        << D << "D the symmetric form with the correction should see the level"
        << " on a jittered lattice (the check could not fail otherwise)";
    std::printf
    (
        "    [pressureGradient difference %dD] jittered %.2f dx, %d interior:"
        " level change %.1e, corrected error %.1e |a| (symmetric corrected"
        " %.2e); %d near the faces, largest difference from symmetric %.1e\n",
        D, amp, int(nInt), maxLevel, maxKC, maxSymKC, int(nNear), maxSurface
    );
}


//- A consistent shift with the kernel correction on: the gradients of the
//  shift correction are L_i-corrected, exact for u = G x and rho = rho0 +
//  b.x on a jittered lattice (the uncorrected ones are not)
template<int D>
void checkCorrectedShiftGradients()
{
    const double amp = 0.1;
    modelEntries ek, en;
    ek.shifting = en.shifting = "type fickian; consistent yes;";
    ek.kgcContinuity = true;
    const caseModels corrected(ek), plain(en);
    double errK = 0, errN = 0;
    label n = 0;
    for (int pass = 0; pass < 2; ++pass)
    {
        termLattice<D> L("wendlandC2", 2.0, blockSize<D>(), 0.01);
        L.jitter(amp, 3);
        setLinearFields(L);
        L.passes(pass ? corrected : plain);
        const std::vector<Vec<D>>& gRho = L.ps.vectorField("shiftGradRho");
        const Vec<D> b = bVec<D>();
        for (label i = 0; i < L.ps.nOwned; ++i)
        {
            if (!(L.faceDistance(i) > L.R + amp*L.dx)) continue;
            if (pass) ++n;
            double e = mag(gRho[i] - b)/mag(b);
            for (int k = 0; k < D; ++k)
            {
                const Vec<D>& gU = L.ps.vectorField(shiftGradUName(k))[i];
                for (int l = 0; l < D; ++l)
                {
                    e = std::max(e, std::abs(gU[l] - Gfull[k][l]));
                }
            }
            (pass ? errK : errN) = std::max(pass ? errK : errN, e);
        }
    }
    ASSERT_GT(n, 0);
    EXPECT_LT(errK, 1e-8) << D << "D corrected shift gradients, linear fields";
    EXPECT_GT(errN, 1e-3) << D << "D uncorrected shift gradients exact on a"
        << " jittered lattice: the check could not fail";
    std::printf
    (
        "    [consistent shift, kernel correction %dD] jittered %.2f dx, %d"
        " interior: gradient error %.1e (without the correction %.2e)\n",
        D, amp, int(n), errK, errN
    );
}



//- laminar viscosity with 'normalise yes' on a slab whose particle volumes
//  are 0.3 % smaller than the lattice's (the mean density drifted up by as
//  much): the Morris sum of u = ((y - c)^2, 0) is 2 nu/1.003 times the
//  lattice's second moment without the normalisation and 2 nu (to the
//  eta^2 guard's 1e-4) with it
template<int D>
void checkNormalisedLaminar()
{
    const double nu = 1e-3, drift = 1.003;
    double err[2] = {0, 0};
    label n = 0;
    for (int normalise = 0; normalise < 2; ++normalise)
    {
        modelEntries e;
        e.viscosity = std::string("type laminar; nu 1e-3; normalise ")
            + (normalise ? "yes;" : "no;");
        const caseModels models(e);
        termLattice<D> L("wendlandC2", 2.0, slabSize<D>(), 0.01, slabPeriodic<D>());
        const double cy = 0.3*L.length(1) + 0.0123;
        for (label i = 0; i < L.ps.size(); ++i)
        {
            L.ps.U[i] = Vec<D>::zero();
            L.ps.U[i][0] = sqr(L.ps.x[i][1] - cy);
            L.ps.m[i] = L.rho0*std::pow(L.dx, D);
            L.ps.rho[i] = drift*L.rho0;
        }
        L.passes(models);
        for (label i = 0; i < L.ps.nOwned; ++i)
        {
            if (!L.fullSupport(i)) continue;
            if (normalise) ++n;
            const double a = L.dUdt()[i][0]/nu;
            err[normalise] = std::max(err[normalise], std::abs(a - 2.0)/2.0);
        }
    }
    ASSERT_GT(n, 0);
    EXPECT_LT(err[1], 1e-3)
        << D << "D normalised laminar viscosity of ((y - c)^2, 0): a_x = 2 nu"
        << " whatever the particle volumes";
    EXPECT_GT(err[0], 2e-3)
        << D << "D laminar viscosity without the normalisation: the volumes'"
        << " 0.3 % should show (the check could not fail otherwise)";
    std::printf
    (
        "    [laminar normalise %dD] volumes 1/%.3f of the lattice's, %d"
        " interior: max |a_x/(2 nu) - 1| %.2e normalised, %.2e not\n",
        D, drift, int(n), err[1], err[0]
    );
}


} // End anonymous namespace


TEST(pressureGradientDifference, levelAndLinearPressure2D) { checkPressureDifference<2>(); }
TEST(pressureGradientDifference, levelAndLinearPressure3D) { checkPressureDifference<3>(); }
TEST(consistentShifting, correctedGradients2D) { checkCorrectedShiftGradients<2>(); }
TEST(consistentShifting, correctedGradients3D) { checkCorrectedShiftGradients<3>(); }
TEST(consistentShifting, gradientsAndCorrection2D) { checkConsistentShift<2>(); }
TEST(consistentShifting, gradientsAndCorrection3D) { checkConsistentShift<3>(); }

TEST(transportVelocityShifting, backgroundPressure)
{
    modelEntries e;
    e.shifting = "type transportVelocity;";
    const caseModels models(e);
    const auto* tv =
        dynamic_cast<const shiftingModels::transportVelocityShifting*>
        (
            &models.shifting()
        );
    ASSERT_NE(tv, nullptr);
    EXPECT_DOUBLE_EQ(tv->backgroundPressure(1000, 20), 1000*20.0*20.0);
    EXPECT_DOUBLE_EQ(tv->backgroundPressure(998.2, 35), 998.2*35.0*35.0);
    EXPECT_TRUE(tv->consistent()) << "transportVelocity is consistent by default";
    EXPECT_TRUE(tv->needsKernelSums());

    modelEntries e2;
    e2.shifting = "type transportVelocity; backgroundPressure 500;";
    const caseModels models2(e2);
    const auto* tv2 =
        dynamic_cast<const shiftingModels::transportVelocityShifting*>
        (
            &models2.shifting()
        );
    ASSERT_NE(tv2, nullptr);
    EXPECT_DOUBLE_EQ(tv2->backgroundPressure(1000, 20), 500.0);
}

TEST(transportVelocityShifting, regularAndJittered2D) { checkTransportVelocity<2>(); }
TEST(transportVelocityShifting, regularAndJittered3D) { checkTransportVelocity<3>(); }

TEST(densitySummationTerm, latticeDensity2D) { checkDensitySummation<2>(); }
TEST(densitySummationTerm, latticeDensity3D) { checkDensitySummation<3>(); }

TEST(monaghanClearyViscosityTerm, rigidRotation2D) { checkMonaghanClearyRotation<2>(); }
TEST(monaghanClearyViscosityTerm, rigidRotation3D) { checkMonaghanClearyRotation<3>(); }

TEST(monaghanClearyViscosityTerm, quadraticShear2D) { checkMonaghanClearyLaplacian<2>(); }
TEST(monaghanClearyViscosityTerm, quadraticShear3D) { checkMonaghanClearyLaplacian<3>(); }

TEST(laminarViscosityTerm, normalisedQuadraticShear2D) { checkNormalisedLaminar<2>(); }
TEST(laminarViscosityTerm, normalisedQuadraticShear3D) { checkNormalisedLaminar<3>(); }


// ************************************************************************* //
