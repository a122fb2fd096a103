/*---------------------------------------------------------------------------*\
Description
    The viscosity terms (artificialViscosity::term, laminarViscosity::term)
    in the solver's passes (evaluatePasses, models from their selectors,
    p = 0 and g = 0 so that dUdt is the viscous term alone), wendlandC2:
      - artificial, rigid rotation u = omega x (x - c) on a block with free
        faces (2D, 3D): zero at every particle (u_ij.x_ij = 0 per pair),
        |a| < 1e-10 of the mean |a| of a compression u = -e (x - c) at the
        same velocity gradient (which must be non-zero);
      - artificial, uniform translation: zero (1e-14 of that scale);
      - laminar, shear u = (s y, 0) on a slab (periodic along x, z): zero
        in the interior, |a| < 1e-10 nu s/h; non-zero in the top row
        (|a_x| > 1e-2 nu s/h: the truncated support);
      - laminar, u = (y^2, 0): a = (2 nu, 0) in the interior within 5e-3
        relative (lattice moment error 1.5e-3 at h/dx 2, eta^2 4e-4);
      - laminar, u = ((y - c)^2, 0) on the slab, every kernel, h/dx 1.3
        and 2.0: a_x = 2 nu in the interior within 2 max(1e-2, 4 D m)/D nu,
        m the latticeTolerance moment bound (the Morris Laplacian test of
        the old operator tests, on the term);
      - monaghanGingold: with beta 0 the artificial term to round-off
        (1e-12 of the compression scale); with beta > 0 zero for a rigid
        rotation and for an expansion (separating pairs), and larger than
        the linear term alone for a compression (the quadratic part adds to
        the dissipation of approaching pairs).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "pairTermTestHelpers.H"
#include <tuple>

using namespace sphTest;

namespace
{

template<int D>
std::array<int, D> blockSize();
template<> std::array<int, 2> blockSize<2>() { return {{20, 18}}; }
template<> std::array<int, 3> blockSize<3>() { return {{12, 11, 12}}; }

template<int D>
std::array<int, D> slabSize();
template<> std::array<int, 2> slabSize<2>() { return {{16, 22}}; }
template<> std::array<int, 3> slabSize<3>() { return {{14, 16, 14}}; }


template<int D>
void checkArtificial()
{
    modelEntries e;
    e.viscosity = "type artificial; alpha 0.1;";
    const caseModels models(e);
    termLattice<D> L("wendlandC2", 2.0, blockSize<D>(), 0.01);
    const Vec<D> c = centre(L);
    const double omega = 2.5;   // |omega| of the rotation fields (about)

    // Compression at the same velocity gradient: the scale, non-zero
    for (label i = 0; i < L.ps.size(); ++i) L.ps.U[i] = -omega*(L.ps.x[i] - c);
    L.passes(models);
    double scale = 0;
    for (label i = 0; i < L.ps.nOwned; ++i) scale += mag(L.dUdt()[i]);
    scale /= L.ps.nOwned;
    ASSERT_GT(scale, 0.0) << "artificial viscosity of a compression";

    // Rigid rotation
    for (label i = 0; i < L.ps.size(); ++i) L.ps.U[i] = rotation<D>(L.ps.x[i] - c);
    L.passes(models);
    double maxRot = 0;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        maxRot = std::max(maxRot, mag(L.dUdt()[i]));
    }
    EXPECT_LT(maxRot, 1e-10*scale)
        << D << "D artificial viscosity of a rigid rotation (tolerance 1e-10"
        << " of the compression's mean |a| " << scale << ")";

    // Uniform translation
    Vec<D> U0;
    for (int d = 0; d < D; ++d) U0[d] = 0.7 - 0.4*d;
    for (label i = 0; i < L.ps.size(); ++i) L.ps.U[i] = U0;
    L.passes(models);
    double maxTr = 0;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        maxTr = std::max(maxTr, mag(L.dUdt()[i]));
    }
    EXPECT_LT(maxTr, 1e-14*scale)
        << D << "D artificial viscosity of a uniform translation (tolerance"
        << " 1e-14 of " << scale << ")";

    std::printf
    (
        "    [artificial %dD] compression mean |a| %.3e, rotation max %.2e,"
        " translation max %.2e\n", D, scale, maxRot, maxTr
    );
}


template<int D>
void checkLaminarShear()
{
    const double nu = 1e-3;
    modelEntries e;
    e.viscosity = "type laminar; nu 1e-3;";
    const caseModels models(e);
    termLattice<D> L("wendlandC2", 2.0, slabSize<D>(), 0.01, slabPeriodic<D>());

    // Linear shear
    const double s = 3.0;
    for (label i = 0; i < L.ps.size(); ++i)
    {
        L.ps.U[i] = Vec<D>::zero();
        L.ps.U[i][0] = s*L.ps.x[i][1];
    }
    L.passes(models);
    const double scale = nu*s/L.h;
    double maxInterior = 0, minTop = HUGE_VAL;
    label nInterior = 0, nTop = 0;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        if (L.fullSupport(i))
        {
            ++nInterior;
            maxInterior = std::max(maxInterior, mag(L.dUdt()[i]));
        }
        else if (L.depth(i) < L.dx)
        {
            ++nTop;
            minTop = std::min(minTop, std::abs(L.dUdt()[i][0]));
        }
    }
    ASSERT_GT(nInterior, 0);
    ASSERT_GT(nTop, 0);
    EXPECT_LT(maxInterior, 1e-10*scale)
        << D << "D laminar viscosity of u = (s y, 0) in the interior"
        << " (tolerance 1e-10 nu s/h)";
    EXPECT_GT(minTop, 1e-2*scale)
        << D << "D laminar viscosity of u = (s y, 0) in the top row"
        << " (truncated support: more than 1e-2 nu s/h)";

    // Quadratic: the Laplacian is (2, 0)
    for (label i = 0; i < L.ps.size(); ++i)
    {
        L.ps.U[i] = Vec<D>::zero();
        L.ps.U[i][0] = sqr(L.ps.x[i][1]);
    }
    L.passes(models);
    double maxErr = 0;
    limitedChecks lim;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        if (!L.fullSupport(i)) continue;
        const Vec<D>& a = L.dUdt()[i];
        maxErr = std::max(maxErr, std::abs(a[0] - 2*nu)/(2*nu));
        lim([&]
        {
            EXPECT_NEAR(a[0], 2*nu, 5e-3*2*nu)
                << D << "D laminar viscosity of u = (y^2, 0): 2 nu within"
                << " 5e-3 relative, y = " << L.ps.x[i][1];
            for (int d = 1; d < D; ++d)
            {
                EXPECT_LT(std::abs(a[d]), 1e-10*2*nu)
                    << D << "D laminar viscosity of u = (y^2, 0), component "
                    << d;
            }
        });
    }
    std::printf
    (
        "    [laminar %dD] shear: interior max |a| %.2e nu s/h, top row min"
        " |a_x| %.2e nu s/h; y^2: interior max |a_x/(2 nu) - 1| %.2e\n",
        D, maxInterior/scale, minTop/scale, maxErr
    );
}


typedef std::tuple<std::string, double> kernelHdx;

std::string paramName(const ::testing::TestParamInfo<kernelHdx>& info)
{
    return std::get<0>(info.param) + "_" + hdxLabel(std::get<1>(info.param));
}


template<int D>
void checkLaminarLaplacian(const std::string& name, const double hdx)
{
    const double nu = 1e-3;
    modelEntries e;
    e.viscosity = "type laminar; nu 1e-3;";
    const caseModels models(e);
    termLattice<D> L(name, hdx, slabSize<D>(), 0.01, slabPeriodic<D>());
    const latticeTolerance tol(name, hdx);
    const double tolLap = std::max(1e-2, 4*D*tol.moment);

    // u = ((y - c)^2, 0): lap u_x = 2 (y is the non-periodic direction:
    // the halos copy their source's velocity)
    const double cy = 0.3*L.length(1) + 0.0123;
    for (label i = 0; i < L.ps.size(); ++i)
    {
        L.ps.U[i] = Vec<D>::zero();
        L.ps.U[i][0] = sqr(L.ps.x[i][1] - cy);
    }
    L.passes(models);
    limitedChecks lim;
    label n = 0;
    for (label i = 0; i < L.ps.nOwned; ++i)
    {
        if (!L.fullSupport(i)) continue;
        ++n;
        lim([&]
        {
            EXPECT_NEAR(L.dUdt()[i][0]/nu, 2.0, 2.0*tolLap/D)
                << name << " " << D << "D h/dx " << hdx
                << " laminar viscosity of ((y - c)^2, 0): 2 nu within "
                << 2.0*tolLap/D << " nu";
        });
    }
    ASSERT_GT(n, 0);
}


class laminarLaplacian2D : public ::testing::TestWithParam<kernelHdx> {};
class laminarLaplacian3D : public ::testing::TestWithParam<kernelHdx> {};

} // End anonymous namespace


namespace
{

//- The viscous accelerations of the field u(x - c) with the model of
//  'viscosity'
template<int D, class Field>
std::vector<Vec<D>> viscousRates
(
    const std::string& viscosity,
    termLattice<D>& L,
    const Field& u
)
{
    modelEntries e;
    e.viscosity = viscosity;
    const caseModels models(e);
    const Vec<D> c = centre(L);
    for (label i = 0; i < L.ps.size(); ++i) L.ps.U[i] = u(L.ps.x[i] - c);
    L.passes(models);
    return std::vector<Vec<D>>(L.dUdt().begin(), L.dUdt().begin() + L.ps.nOwned);
}


template<int D>
void checkMonaghanGingold()
{
    termLattice<D> L("wendlandC2", 2.0, blockSize<D>(), 0.01);
    const double e = 2.5;
    const auto compression = [&](const Vec<D>& r) { return -e*r; };
    const auto expansion = [&](const Vec<D>& r) { return e*r; };

    const auto art = viscousRates<D>("type artificial; alpha 0.1;", L, compression);
    const auto mg0 = viscousRates<D>("type monaghanGingold; alpha 0.1;", L, compression);
    const auto mg = viscousRates<D>
    (
        "type monaghanGingold; alpha 0.1; beta 2;", L, compression
    );
    double scale = 0, diff0 = 0;
    label larger = 0, moving = 0;
    for (size_t i = 0; i < art.size(); ++i)
    {
        scale += mag(art[i])/art.size();
        diff0 = std::max(diff0, mag(mg0[i] - art[i]));
        if (mag(art[i]) > 1e-12)
        {
            ++moving;
            larger += (mag(mg[i]) > mag(art[i]));
        }
    }
    ASSERT_GT(scale, 0.0);
    ASSERT_GT(moving, 0);
    EXPECT_LT(diff0, 1e-12*scale)
        << D << "D monaghanGingold with beta 0 against artificial (tolerance"
        << " 1e-12 of the compression scale " << scale << ")";
    EXPECT_EQ(larger, moving)
        << D << "D monaghanGingold beta 2: |a| above the linear term's at every"
        << " particle the compression moves";

    double maxRot = 0, maxExp = 0;
    for (const auto& a : viscousRates<D>
    (
        "type monaghanGingold; alpha 0.1; beta 2;", L,
        [](const Vec<D>& r) { return rotation<D>(r); }
    ))
    {
        maxRot = std::max(maxRot, mag(a));
    }
    for (const auto& a : viscousRates<D>
    (
        "type monaghanGingold; alpha 0.1; beta 2;", L, expansion
    ))
    {
        maxExp = std::max(maxExp, mag(a));
    }
    EXPECT_LT(maxRot, 1e-10*scale)
        << D << "D monaghanGingold of a rigid rotation (tolerance 1e-10 of "
        << scale << ")";
    EXPECT_LT(maxExp, 1e-14*scale)
        << D << "D monaghanGingold of an expansion: separating pairs only";
    std::printf
    (
        "    [monaghanGingold %dD] beta 0 vs artificial %.2e, rotation %.2e,"
        " expansion %.2e (scale %.3e)\n", D, diff0, maxRot, maxExp, scale
    );
}

} // End anonymous namespace


TEST(monaghanGingoldTerm, againstArtificialRotationExpansion2D)
{
    checkMonaghanGingold<2>();
}


TEST(monaghanGingoldTerm, againstArtificialRotationExpansion3D)
{
    checkMonaghanGingold<3>();
}


TEST(artificialViscosityTerm, rigidRotationAndTranslation2D)
{
    checkArtificial<2>();
}

TEST(artificialViscosityTerm, rigidRotationAndTranslation3D)
{
    checkArtificial<3>();
}

TEST(laminarViscosityTerm, linearAndQuadraticShear2D)
{
    checkLaminarShear<2>();
}

TEST(laminarViscosityTerm, linearAndQuadraticShear3D)
{
    checkLaminarShear<3>();
}

TEST_P(laminarLaplacian2D, quadratic)
{
    checkLaminarLaplacian<2>(std::get<0>(GetParam()), std::get<1>(GetParam()));
}

TEST_P(laminarLaplacian3D, quadratic)
{
    checkLaminarLaplacian<3>(std::get<0>(GetParam()), std::get<1>(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(allKernels, laminarLaplacian2D, allKernelsBothHdx(), paramName);
INSTANTIATE_TEST_SUITE_P(allKernels, laminarLaplacian3D, allKernelsBothHdx(), paramName);


// ************************************************************************* //
