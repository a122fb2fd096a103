/*---------------------------------------------------------------------------*\
Description
    The density diffusion terms (densityDiffusionTerm with the corrections
    of fourtakas and antuono, the latter with its prePassTerm giving
    gradRho; molteniColagrossi without correction) in the solver's passes
    (evaluatePasses, models from their selectors, U = 0 so that dRhodt is
    the diffusion alone), wendlandC2 h/dx 2, delta 0.1, c0 20, g = -9.81 e_y,
    on the hydrostatic density rho = rho0 + rho0 g.(x - x_top)/c0^2 (the
    linear field Fourtakas' correction removes).  Scale of the term:
    S = delta c0 2 rho0 |g|/c0^2 (delta h c0 |psi|/h, psi = 2 |grad rho| h):
      - slab (periodic along x, z; free faces at y = 0, top), 2D and 3D:
        fourtakas |dRhodt| < 1e-10 S at every fluid particle, interior and
        free faces; molteniColagrossi > 1e-4 S at every particle of the
        interior (V_j = m/rho_j varies with the density: the lattice
        symmetry does not cancel the sum: 4.9e-4 S) and > 1e-2 S in the top row (the
        difference the correction makes); antuono < 1e-10 S everywhere
        (its renormalised gradient is exact for a linear field);
      - jittered block (free faces, positions moved by up to 0.1 dx), 2D:
        in the interior fourtakas and antuono < 1e-10 S, molteniColagrossi
        > 1e-3 S somewhere (no lattice symmetry left);
      - a linear field that is not hydrostatic (gradient along x and y),
        jittered block, 2D: antuono < 1e-10 S in the interior, fourtakas
        not (> 1e-3 S somewhere).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "pairTermTestHelpers.H"

using namespace sphTest;

namespace
{

const double gravity = 9.81;
const double c0 = 20;
const double rho0 = 1000;

double scaleS()
{
    return 0.1*c0*2*rho0*gravity/(c0*c0);
}


//- dRhodt of the diffusion model 'type' for the density rho(x)
template<int D, class Rho>
std::vector<double> diffusionRate
(
    termLattice<D>& L,
    const std::string& type,
    const Rho& rho
)
{
    modelEntries e;
    e.diffusion = "type " + type + "; delta 0.1;";
    const caseModels models(e, rho0);
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        L.ps.rho[i] = rho(L.ps.x[i]);
        L.ps.p[i] = models.eos->pressure(L.ps.rho[i]);
        L.ps.U[i] = Vec<D>::zero();
    }
    L.passes(models);
    return std::vector<double>(L.dRhodt().begin(), L.dRhodt().begin() + L.ps.nOwned);
}


template<int D>
std::array<int, D> slabSize();
template<> std::array<int, 2> slabSize<2>() { return {{16, 22}}; }
template<> std::array<int, 3> slabSize<3>() { return {{10, 16, 10}}; }


template<int D>
void checkHydrostaticSlab()
{
    termLattice<D> L("wendlandC2", 2.0, slabSize<D>(), 0.01, slabPeriodic<D>(), rho0, c0);
    L.g[1] = -gravity;
    const double yTop = L.length(1);
    const auto rho = [&](const Vec<D>& x)
    {
        return rho0 + rho0*L.g[1]*(x[1] - yTop)/(c0*c0);
    };
    const double S = scaleS();

    const std::vector<double> F = diffusionRate(L, "fourtakas", rho);
    const std::vector<double> A = diffusionRate(L, "antuono", rho);
    const std::vector<double> MC = diffusionRate(L, "molteniColagrossi", rho);

    double maxF = 0, maxA = 0, minMCinterior = HUGE_VAL, minMCtop = HUGE_VAL;
    label nInterior = 0, nTop = 0;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        maxF = std::max(maxF, std::abs(F[i]));
        maxA = std::max(maxA, std::abs(A[i]));
        if (L.fullSupport(i))
        {
            ++nInterior;
            minMCinterior = std::min(minMCinterior, std::abs(MC[i]));
        }
        else if (L.depth(i) < L.dx)
        {
            ++nTop;
            minMCtop = std::min(minMCtop, std::abs(MC[i]));
        }
    }
    ASSERT_GT(nInterior, 0);
    ASSERT_GT(nTop, 0);
    EXPECT_LT(maxF, 1e-10*S)
        << D << "D fourtakas diffusion of the hydrostatic density, every"
        << " particle (tolerance 1e-10 S, S = " << S << ")";
    EXPECT_LT(maxA, 1e-10*S)
        << D << "D antuono diffusion of the hydrostatic density, every"
        << " particle (tolerance 1e-10 S)";
    EXPECT_GT(minMCinterior, 1e-4*S)
        << D << "D molteniColagrossi diffusion of the hydrostatic density,"
        << " interior: more than 1e-4 S (what fourtakas' correction removes)";
    EXPECT_GT(minMCtop, 1e-2*S)
        << D << "D molteniColagrossi diffusion of the hydrostatic density,"
        << " top row: more than 1e-2 S (what fourtakas' correction removes)";
    std::printf
    (
        "    [%dD slab] |dRhodt|/S: fourtakas max %.2e, antuono max %.2e,"
        " molteniColagrossi interior min %.2e, top row min %.2e\n",
        D, maxF/S, maxA/S, minMCinterior/S, minMCtop/S
    );
}


//- Interior maximum of |r| over the particles of a (jittered) block
double interiorMax
(
    const termLattice<2>& L,
    const std::vector<double>& r
)
{
    double m = 0;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        // a jitter of 0.1 dx moves a neighbour by at most 0.2 dx
        if (L.faceDistance(i) + 0.5*L.dx > L.R + 0.2*L.dx)
        {
            m = std::max(m, std::abs(r[i]));
        }
    }
    return m;
}

} // End anonymous namespace


TEST(densityDiffusionTerm, hydrostaticSlab2D)
{
    checkHydrostaticSlab<2>();
}

TEST(densityDiffusionTerm, hydrostaticSlab3D)
{
    checkHydrostaticSlab<3>();
}


TEST(densityDiffusionTerm, hydrostaticJittered2D)
{
    termLattice<2> L("wendlandC2", 2.0, {{22, 22}}, 0.01, {{false, false}}, rho0, c0);
    L.jitter(0.1);
    L.g[1] = -gravity;
    const double yTop = L.length(1);
    const auto rho = [&](const Vec<2>& x)
    {
        return rho0 + rho0*L.g[1]*(x[1] - yTop)/(c0*c0);
    };
    const double S = scaleS();
    const double mF = interiorMax(L, diffusionRate(L, "fourtakas", rho));
    const double mA = interiorMax(L, diffusionRate(L, "antuono", rho));
    const double mMC = interiorMax(L, diffusionRate(L, "molteniColagrossi", rho));
    EXPECT_LT(mF, 1e-10*S)
        << "fourtakas diffusion of the hydrostatic density, jittered, interior"
        << " (tolerance 1e-10 S)";
    EXPECT_LT(mA, 1e-10*S)
        << "antuono diffusion of the hydrostatic density, jittered, interior"
        << " (tolerance 1e-10 S)";
    EXPECT_GT(mMC, 1e-3*S)
        << "molteniColagrossi diffusion of the hydrostatic density, jittered,"
        << " interior: more than 1e-3 S";
    std::printf
    (
        "    [2D jittered] interior max |dRhodt|/S: fourtakas %.2e, antuono"
        " %.2e, molteniColagrossi %.2e\n", mF/S, mA/S, mMC/S
    );
}


TEST(densityDiffusionTerm, antuonoLinearNotHydrostatic2D)
{
    termLattice<2> L("wendlandC2", 2.0, {{22, 22}}, 0.01, {{false, false}}, rho0, c0);
    L.jitter(0.1);
    L.g[1] = -gravity;
    // |grad rho| of the hydrostatic field, along (1, 1)/sqrt(2)
    const double G = rho0*gravity/(c0*c0)/std::sqrt(2.0);
    const auto rho = [&](const Vec<2>& x)
    {
        return rho0 + G*(x[0] + x[1]);
    };
    const double S = scaleS();
    const double mA = interiorMax(L, diffusionRate(L, "antuono", rho));
    const double mF = interiorMax(L, diffusionRate(L, "fourtakas", rho));
    EXPECT_LT(mA, 1e-10*S)
        << "antuono diffusion of a linear density, jittered, interior"
        << " (tolerance 1e-10 S)";
    EXPECT_GT(mF, 1e-3*S)
        << "fourtakas diffusion of a non-hydrostatic linear density, jittered,"
        << " interior: more than 1e-3 S";
    std::printf
    (
        "    [2D jittered, rho linear along (1, 1)] interior max |dRhodt|/S:"
        " antuono %.2e, fourtakas %.2e\n", mA/S, mF/S
    );
}


// ************************************************************************* //
