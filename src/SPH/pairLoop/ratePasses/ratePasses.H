/*---------------------------------------------------------------------------*\
Description
    The neighbour passes of one rate evaluation and the wall guard, for a
    compile-time dimension and the run's kernel (gatheredKernel.H: the
    passes read the kernel only through the gathered neighbour lists, so
    they are compiled once per dimension; definitions in ratePassesI.H,
    instantiated in ratePasses_<D>D.C, which compile in parallel):

      evaluatePasses:
        0. with densityEquation summation, the fluid density from the
           kernel sum (densitySummationTerm) and its pressure and volume;
        1. the models' pre-passes (the Adami wall extrapolation, the
           renormalised density gradient of the antuono diffusion), each a
           fusedLoop over the particles it selects; halos refreshed;
        2. the rate loop: one fusedLoop of the terms of the case,
             [renormalisationTerm] [kernelSumsTerm] shifting's term,
             continuityTerm, viscosity's term, diffusion's term,
             pressureGradientTerm
           (bracketed: only when an option needs them), with the models'
           terms chosen from their type lists (viscosityTypes.H,
           densityDiffusionTypes.H, particleShiftingTypes.H), and gravity
           as the rates' start value; dUdt and dRhodt of the fluid (and of
           the walls of a model that evolves their density).

      (rates false: the pre-passes only, for a restart that read the rates)

      wallGuardPass: the wall model's guard after the step (if it has one).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_ratePasses_H
#define SPH_ratePasses_H

#include "evaluationState.H"
#include "cellList.H"
#include "gatheredKernel.H"
#include "equationOfState.H"
#include "viscosityModel.H"
#include "densityDiffusion.H"
#include "wallBoundary.H"
#include "particleShifting.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- The models and options of the scheme, as the passes see them
struct schemeModels
{
    const equationOfState& eos;
    const viscosityModel& viscosity;
    const densityDiffusion& diffusion;
    const wallBoundary& walls;
    const particleShifting& shifting;

    //- Kernel-gradient correction of the continuity / momentum terms
    bool kgcContinuity;
    bool kgcMomentum;

    //- Tensile instability control
    bool tic;
    //- Density from the kernel sum (densitySummationTerm) before the
    //  other passes, instead of the continuity equation
    bool summationDensity;
    //- The (p_j - p_i) pressure gradient away from free surfaces
    bool pressureDifference;
};


template<int D>
void evaluatePasses
(
    const gatheredKernel<D>& kern,
    const schemeModels& models,
    const evaluationState<D>& state,
    cellList<D>& cells,
    const bool rates = true
);


template<int D>
void wallGuardPass
(
    const gatheredKernel<D>& kern,
    const schemeModels& models,
    particleSet<D>& ps,
    const cellList<D>& cells,
    const double dx
);

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
