/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::shiftingModels::fickianShifting

Description
    Fickian particle shifting of Lind, Xu, Stansby & Rogers (J. Comput. Phys.
    231 (2012) 1499-1523), in the form of Skillen et al. (CMAME 265 (2013)
    163-173) for weakly-compressible SPH:

        dr_i = -D grad Gamma_i,   D = A h U dt,   |dr_i| <= maxShift dx

with U = |u_i| (velocity local, Lind) or the largest fluid speed (velocity
max, the default, in the spirit of Sun et al. 2017: stagnation regions,
where the flow stretches the distribution most, are shifted too)

    with grad Gamma_i = sum_j grad_i W_ij V_j (-grad Gamma points toward the
    voids, as the notes say).  With 'consistent yes' the velocity and
    density are corrected for the shift to first order (see
    particleShifting): in a sheared internal flow the uncorrected shift
    diffuses momentum.

Usage
    shifting { type fickian; A 2; consistent yes; }

SourceFiles
    fickianShifting.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_shiftingModels_fickianShifting_H
#define SPH_shiftingModels_fickianShifting_H

#include "particleShifting.H"
#include "pairTerm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shiftingModels
{

class fickianShifting
:
    public particleShifting
{


public:

    //- Runtime type information
    TypeName("fickian");

    explicit fickianShifting(const dictionary& dict);

    //- The rate loop's kernel sums only (kernelSumsTerm)
    template<int D>
    using term = emptyTerm<D>;

    virtual bool needsKernelSums() const { return true; }

    //- dr_i = -A h U dt grad Gamma_i (particleShiftingI.H)
    virtual void shift(particleSet<2>& ps, const shiftingStep& step) const;
    virtual void shift(particleSet<3>& ps, const shiftingStep& step) const;

};

} // End namespace shiftingModels
} // End namespace SPH
} // End namespace Foam

#endif
