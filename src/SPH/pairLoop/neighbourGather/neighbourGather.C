/*---------------------------------------------------------------------------*\
License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "neighbourGather.H"
#include <immintrin.h>
#include <atomic>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

namespace
{

//- The candidate ranges of x_i, room for them in the list, and the arrays
//  both implementations read and write
template<int D>
struct listView
{
    label b[cellList<D>::maxRanges], e[cellList<D>::maxRanges];
    int nr;
    double R2;
    const label* ord;
    label* jb;
    double* r2b;
    double* rb[D];
    const double* xs[D];

    listView
    (
        const cellList<D>& cells,
        const Vec<D>& xi,
        pairBuffer<D>& buf,
        const bool markedOnly
    )
    {
        nr = cells.supportRanges(xi, b, e);
        if (markedOnly)
        {
            int kept = 0;
            for (int r = 0; r < nr; ++r)
            {
                b[kept] = b[r];
                e[kept] = e[r];
                kept += int(cells.anyMarked(b[r], e[r]));
            }
            nr = kept;
        }
        label total = 0;
        for (int r = 0; r < nr; ++r) total += e[r] - b[r];
        buf.reserve(total);
        R2 = cells.R()*cells.R();
        ord = cells.order().data();
        jb = buf.j.data();
        r2b = buf.r2.data();
        for (int d = 0; d < D; ++d)
        {
            rb[d] = buf.rij[d].data();
            xs[d] = cells.sortedCoord(d);
        }
    }
};

//- Null pairs from nb to the next whole block
template<int D>
inline label pad(const label i, const label nb, const double R2, pairBuffer<D>& buf)
{
    const label padded = ((nb + pairLanes - 1)/pairLanes)*pairLanes;
    for (label q = nb; q < padded; ++q)
    {
        buf.j[q] = i;
        for (int d = 0; d < D; ++d) buf.rij[d][q] = 0;
        buf.r2[q] = R2;
    }
    return padded;
}

bool cpuHasAvx512()
{
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
}

} // End anonymous namespace


bool avx512Gather()
{
    static const bool has = cpuHasAvx512();
    return has;
}


namespace
{
    std::atomic<bool> rowLanesOn(true);
}

bool rowLanesEnabled()
{
    return rowLanesOn.load(std::memory_order_relaxed);
}

void setRowLanes(const bool on)
{
    rowLanesOn.store(on, std::memory_order_relaxed);
}


bool rowLanesCpu()
{
    static const bool has =
        (__builtin_cpu_init(), __builtin_cpu_supports("x86-64-v4") != 0);
    return has;
}


template<int D>
label gatherNeighboursScalar
(
    const cellList<D>& cells,
    const Vec<D>* __restrict__ p,
    const label i,
    pairBuffer<D>& buf,
    label& padded,
    const bool markedOnly
)
{
    const Vec<D> xi = p[i];
    const listView<D> v(cells, xi, buf, markedOnly);
    const label* __restrict__ ord = v.ord;
    label* __restrict__ jb = v.jb;
    double* __restrict__ r2b = v.r2b;
    double* const* rb = v.rb;
    const double* const* xs = v.xs;
    const double R2 = v.R2;

    label nb = 0;
    for (int r = 0; r < v.nr; ++r)
    {
        for (label k = v.b[r]; k < v.e[r]; ++k)
        {
            const label j = ord[k];
            Vec<D> rij;
            for (int d = 0; d < D; ++d) rij[d] = xi[d] - xs[d][k];
            const double r2 = magSqr(rij);
            jb[nb] = j;
            for (int d = 0; d < D; ++d) rb[d][nb] = rij[d];
            r2b[nb] = r2;
            nb += label((r2 < R2) & (j != i));
        }
    }
    padded = pad(i, nb, R2, buf);
    return nb;
}


// The AVX-512 one is compiled for AVX-512 (a target attribute on the template
// does not reach its instances with this compiler; the pragma does)
#pragma GCC push_options
#pragma GCC target("avx512f,avx512vl")
// r^2 as the scalar loop forms it (no fused multiply-add): the same lists
#pragma GCC optimize("fp-contract=off")

template<int D>
label gatherNeighboursAvx512
(
    const cellList<D>& cells,
    const Vec<D>* __restrict__ p,
    const label i,
    pairBuffer<D>& buf,
    label& padded,
    const bool markedOnly
)
{
    static_assert(sizeof(label) == 4, "32-bit labels");

    const Vec<D> xi = p[i];
    const listView<D> v(cells, xi, buf, markedOnly);
    const label* __restrict__ ord = v.ord;
    label* __restrict__ jb = v.jb;
    double* __restrict__ r2b = v.r2b;
    double* const* rb = v.rb;
    const double* const* xs = v.xs;
    const double R2 = v.R2;

    __m512d xiv[D];
    for (int d = 0; d < D; ++d) xiv[d] = _mm512_set1_pd(xi[d]);
    const __m512d R2v = _mm512_set1_pd(R2);
    const __m256i iv = _mm256_set1_epi32(i);

    label nb = 0;
    for (int r = 0; r < v.nr; ++r)
    {
        for (label k = v.b[r]; k < v.e[r]; k += 8)
        {
            const label left = v.e[r] - k;
            const __mmask8 live =
                left >= 8 ? __mmask8(0xff) : __mmask8((1u << left) - 1);
            const __m256i jv = _mm256_maskz_loadu_epi32(live, ord + k);
            __m512d rv[D];
            __m512d r2v = _mm512_setzero_pd();
            for (int d = 0; d < D; ++d)
            {
                const __m512d xj =
                    _mm512_mask_loadu_pd(xiv[d], live, xs[d] + k);
                rv[d] = _mm512_sub_pd(xiv[d], xj);
                r2v = _mm512_add_pd(r2v, _mm512_mul_pd(rv[d], rv[d]));
            }
            const __mmask8 keep =
                _mm512_mask_cmp_pd_mask(live, r2v, R2v, _CMP_LT_OQ)
              & _mm256_cmpneq_epi32_mask(jv, iv);
            _mm256_storeu_si256
            (
                reinterpret_cast<__m256i*>(jb + nb),
                _mm256_maskz_compress_epi32(keep, jv)
            );
            for (int d = 0; d < D; ++d)
            {
                _mm512_storeu_pd(rb[d] + nb, _mm512_maskz_compress_pd(keep, rv[d]));
            }
            _mm512_storeu_pd(r2b + nb, _mm512_maskz_compress_pd(keep, r2v));
            nb += __builtin_popcount(keep);
        }
    }
    padded = pad(i, nb, R2, buf);
    return nb;
}

template label gatherNeighboursAvx512<2>
(const cellList<2>&, const Vec<2>*, label, pairBuffer<2>&, label&, bool);
template label gatherNeighboursAvx512<3>
(const cellList<3>&, const Vec<3>*, label, pairBuffer<3>&, label&, bool);

#pragma GCC pop_options


template<int D>
label gatherNeighbours
(
    const cellList<D>& cells,
    const Vec<D>* p,
    const label i,
    pairBuffer<D>& buf,
    label& padded,
    const bool markedOnly
)
{
    return avx512Gather()
        ? gatherNeighboursAvx512<D>(cells, p, i, buf, padded, markedOnly)
        : gatherNeighboursScalar<D>(cells, p, i, buf, padded, markedOnly);
}


#define SPH_gatherInstances(D)                                                \
    template label gatherNeighbours<D>                                        \
    (const cellList<D>&, const Vec<D>*, label, pairBuffer<D>&, label&, bool); \
    template label gatherNeighboursScalar<D>                                  \
    (const cellList<D>&, const Vec<D>*, label, pairBuffer<D>&, label&, bool);

SPH_gatherInstances(2)
SPH_gatherInstances(3)

#undef SPH_gatherInstances

} // End namespace SPH
} // End namespace Foam

// ************************************************************************* //
