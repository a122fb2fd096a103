/*---------------------------------------------------------------------------*\
Description
    The blow-up backup of a step (stepBackup) and the reorder of a particle
    set (particleSet::permute through one spare buffer per field type,
    swapped with each field in turn):
      - permute gives entry k = old entry order[k] for every field, base and
        extra, of every type (vectors, scalars, bytes, labels), also when
        the fields are reordered one after the other through the same
        spare, and compact() keeps the chosen entries in their order;
      - a backup taken before a "step" that changes x, U, rho, p and the
        rates and reorders the particles (twice, as the evaluations of a
        step may; the backup composes the reorders into its index, its
        fields stay) rebuilds exactly the state before the step in the new
        order: x, U, rho, p and the rates from the backup, mass, type and id
        from the set; without rates it registers none.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "sphTestHelpers.H"
#include "stepBackup.H"
#include <random>
#include <algorithm>
#include <numeric>
#include <omp.h>

using namespace sphTest;

namespace
{

template<int D>
particleSet<D> randomSet(const label n, std::mt19937& gen)
{
    std::uniform_real_distribution<double> u(-1, 1);
    particleSet<D> ps;
    ps.addVector("dUdt");
    ps.addScalar("dRhodt");
    ps.addScalar("V");
    ps.resize(n);
    ps.nOwned = n;
    std::vector<Vec<D>>& a = ps.vectorField("dUdt");
    std::vector<double>& dr = ps.scalarField("dRhodt");
    std::vector<double>& V = ps.scalarField("V");
    for (label i = 0; i < n; ++i)
    {
        for (int d = 0; d < D; ++d)
        {
            ps.x[i][d] = u(gen);
            ps.U[i][d] = u(gen);
            ps.Uw[i][d] = u(gen);
            a[i][d] = u(gen);
        }
        ps.rho[i] = 1000 + u(gen);
        ps.p[i] = 1e4*u(gen);
        ps.m[i] = 1 + u(gen);
        ps.type[i] = std::uint8_t(i % 3 == 0 ? wallParticle : fluidParticle);
        ps.id[i] = 7*i + 3;
        dr[i] = u(gen);
        V[i] = u(gen);
    }
    return ps;
}


std::vector<label> randomOrder(const label n, std::mt19937& gen)
{
    std::vector<label> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), gen);
    return order;
}


template<int D>
void expectEntry
(
    const particleSet<D>& ps,
    const label k,
    const particleSet<D>& old,
    const label i
)
{
    for (int d = 0; d < D; ++d)
    {
        ASSERT_EQ(ps.x[k][d], old.x[i][d]);
        ASSERT_EQ(ps.U[k][d], old.U[i][d]);
        ASSERT_EQ(ps.Uw[k][d], old.Uw[i][d]);
        ASSERT_EQ(ps.vectorField("dUdt")[k][d], old.vectorField("dUdt")[i][d]);
    }
    ASSERT_EQ(ps.rho[k], old.rho[i]);
    ASSERT_EQ(ps.p[k], old.p[i]);
    ASSERT_EQ(ps.m[k], old.m[i]);
    ASSERT_EQ(ps.type[k], old.type[i]);
    ASSERT_EQ(ps.id[k], old.id[i]);
    ASSERT_EQ(ps.scalarField("dRhodt")[k], old.scalarField("dRhodt")[i]);
    ASSERT_EQ(ps.scalarField("V")[k], old.scalarField("V")[i]);
}


template<int D>
void permuteEveryField()
{
    std::mt19937 gen(11);
    const label n = 5003;
    particleSet<D> ps(randomSet<D>(n, gen));
    const particleSet<D> old(ps);
    const std::vector<label> order(randomOrder(n, gen));

    ps.permute(order);
    ASSERT_EQ(ps.nOwned, n);
    ASSERT_EQ(ps.size(), n);
    for (label k = 0; k < n; ++k) expectEntry(ps, k, old, order[k]);

    // compact: every third entry dropped, the others keep their order
    std::vector<bool> keep(n);
    for (label i = 0; i < n; ++i) keep[i] = (i % 3 != 1);
    const particleSet<D> before(ps);
    const label removed = ps.compact(keep);
    ASSERT_EQ(removed, n/3 + (n % 3 > 1));
    ASSERT_EQ(ps.size(), n - removed);
    label k = 0;
    for (label i = 0; i < n; ++i)
    {
        if (keep[i]) expectEntry(ps, k++, before, i);
    }
    ASSERT_EQ(k, ps.nOwned);

    // A reorder of particles nearly in cell order (a few moved, the rest in
    // runs): block copies of the runs, on 1 to 3 threads
    std::vector<label> near(ps.nOwned);
    std::iota(near.begin(), near.end(), 0);
    std::uniform_int_distribution<label> pick(0, ps.nOwned - 1);
    for (int m = 0; m < 40; ++m)
    {
        const label from = pick(gen), to = pick(gen);
        const label v = near[from];
        near.erase(near.begin() + from);
        near.insert(near.begin() + to, v);
    }
    const detail::fieldPermutation perm(near);
    EXPECT_GT(perm.nRuns(), 40);
    EXPECT_LT(perm.nRuns(), 200);
    EXPECT_EQ(detail::fieldPermutation(randomOrder(ps.nOwned, gen)).nRuns(), 0);
    const int threads = omp_get_max_threads();
    for (int T = 1; T <= 3; ++T)
    {
        omp_set_num_threads(T);
        particleSet<D> q(ps);
        q.permute(perm);
        for (label j = 0; j < q.nOwned; ++j) expectEntry(q, j, ps, near[j]);
    }
    omp_set_num_threads(threads);
}


template<int D>
void backupRebuildsTheStateBeforeTheStep(const bool withRates)
{
    std::mt19937 gen(5);
    const label n = 4001;
    particleSet<D> ps(randomSet<D>(n, gen));
    if (!withRates)
    {
        ps.vectors.erase("dUdt");
        ps.scalars.erase("dRhodt");
    }
    const particleSet<D> start(ps);

    stepBackup<D> backup;
    backup.take(ps, 0.25, 17, withRates);

    // The "step": every evolving field changes, the particles are
    // reordered twice, and the backup follows each reorder
    std::vector<label> total(n);
    std::iota(total.begin(), total.end(), 0);
    for (int pass = 0; pass < 2; ++pass)
    {
        for (label i = 0; i < n; ++i)
        {
            for (int d = 0; d < D; ++d)
            {
                ps.x[i][d] += 0.1;
                ps.U[i][d] *= 2;
            }
            ps.rho[i] += 1;
            ps.p[i] -= 3;
            if (withRates)
            {
                ps.vectorField("dUdt")[i][0] += 5;
                ps.scalarField("dRhodt")[i] += 5;
            }
        }
        const std::vector<label> order(randomOrder(n, gen));
        ps.permute(order);
        backup.permute(order);
        std::vector<label> t(n);
        for (label k = 0; k < n; ++k) t[k] = total[order[k]];
        total.swap(t);
    }

    EXPECT_EQ(backup.time(), 0.25);
    EXPECT_EQ(backup.timeIndex(), 17);
    const particleSet<D> s(backup.state(ps));
    ASSERT_EQ(s.nOwned, n);
    ASSERT_EQ(s.size(), n);
    ASSERT_EQ(s.hasVector("dUdt"), withRates);
    ASSERT_EQ(s.hasScalar("dRhodt"), withRates);
    for (label k = 0; k < n; ++k)
    {
        const label i = total[k];
        for (int d = 0; d < D; ++d)
        {
            ASSERT_EQ(s.x[k][d], start.x[i][d]);
            ASSERT_EQ(s.U[k][d], start.U[i][d]);
            if (withRates)
            {
                ASSERT_EQ(s.vectorField("dUdt")[k][d], start.vectorField("dUdt")[i][d]);
            }
        }
        ASSERT_EQ(s.rho[k], start.rho[i]);
        ASSERT_EQ(s.p[k], start.p[i]);
        ASSERT_EQ(s.m[k], start.m[i]);
        ASSERT_EQ(s.type[k], start.type[i]);
        ASSERT_EQ(s.id[k], start.id[i]);
        if (withRates)
        {
            ASSERT_EQ(s.scalarField("dRhodt")[k], start.scalarField("dRhodt")[i]);
        }
    }
}

} // End anonymous namespace


TEST(stepBackup, permuteEveryField2D) { permuteEveryField<2>(); }
TEST(stepBackup, permuteEveryField3D) { permuteEveryField<3>(); }

TEST(stepBackup, rebuildsTheStateBeforeTheStep2D)
{
    backupRebuildsTheStateBeforeTheStep<2>(true);
}
TEST(stepBackup, rebuildsTheStateBeforeTheStep3D)
{
    backupRebuildsTheStateBeforeTheStep<3>(true);
}
TEST(stepBackup, rebuildsTheStateWithoutRates)
{
    backupRebuildsTheStateBeforeTheStep<2>(false);
}


// ************************************************************************* //
