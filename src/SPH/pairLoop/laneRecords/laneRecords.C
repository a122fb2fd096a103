/*---------------------------------------------------------------------------*\
License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "laneRecords.H"
#include <cmath>
#include <omp.h>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

int detectIsa()
{
    __builtin_cpu_init();
    if (__builtin_cpu_supports("x86-64-v4")) return 2;
    if (__builtin_cpu_supports("x86-64-v3")) return 1;
    return 0;
}

} // End anonymous namespace


int Foam::SPH::laneRecordIsa()
{
    static const int isa = detectIsa();
    return isa;
}


template<int D>
void Foam::SPH::buildLaneRecords
(
    const particleSet<D>& ps,
    std::vector<double>& rec
)
{
    constexpr int W = laneRecord<D>::width;
    constexpr int sU = laneRecord<D>::slot(laneField::U);
    constexpr int sUw = laneRecord<D>::slot(laneField::Uw);
    constexpr int sRho = laneRecord<D>::slot(laneField::rho);
    constexpr int sP = laneRecord<D>::slot(laneField::p);
    constexpr int sM = laneRecord<D>::slot(laneField::m);
    const label n = ps.size();
    rec.resize(std::size_t(W)*n + laneRecordSlots);

    const auto fill = [&](const label i)
    {
        double* __restrict__ r = rec.data() + std::size_t(W)*i;
        for (int d = 0; d < D; ++d)
        {
            r[sU + d] = ps.U[i][d];
            r[sUw + d] = ps.Uw[i][d];
        }
        r[sRho] = ps.rho[i];
        r[sP] = ps.p[i];
        if constexpr (sM >= 0)
        {
            r[sM] = std::copysign(ps.m[i], ps.type[i] == fluidParticle ? 1.0 : -1.0);
        }
    };

    #pragma omp parallel
    {
        // The owned entries by the threads' own ranges (the loop's reads
        // of a thread's particles come from its cache), the halos shared
        label b, e;
        ps.ranges.range(ps.nOwned, b, e);
        for (label i = b; i < e; ++i) fill(i);
        #pragma omp for schedule(static) nowait
        for (label i = ps.nOwned; i < n; ++i) fill(i);
    }
    for (int s = 0; s < laneRecordSlots; ++s) rec[std::size_t(W)*n + s] = 0;
}


template void Foam::SPH::buildLaneRecords<2>
(const particleSet<2>&, std::vector<double>&);
template void Foam::SPH::buildLaneRecords<3>
(const particleSet<3>&, std::vector<double>&);

// ************************************************************************* //
