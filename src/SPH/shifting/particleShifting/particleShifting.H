/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::particleShifting

Description
    Particle shifting: after each step the fluid particles are moved by a
    small displacement dr_i down the gradient of the particle concentration
    (Gamma), which keeps the distribution isotropic where the flow stretches
    it (stagnation points, Taylor-Green, long runs).  grad Gamma is gathered in
    the fused rate loop, so 'none' costs nothing.

    Near a free surface (Gamma_i < gammaInterior) only the part of dr_i
    tangential to the surface (normal n = -grad Gamma/|grad Gamma|) is applied,
    and particles on the surface (Gamma_i < gammaSurface) are not shifted.
    With delta-plus shifting the normal part of the repulsion of pairs
    closer than closePairRadius dx is kept (see deltaPlusShifting).

    With 'consistent yes' the velocity and the density of a shifted particle
    are interpolated to its new position to first order (shiftCorrectionTerm:
    u_i += grad u_i . dr_i, rho_i += grad rho_i . dr_i, the gradients of the
    step's last evaluation), the ALE correction of Sun et al. (CMAME 348
    (2019) 912-934) to first order in dt.  Without it a shift diffuses
    momentum (of order |dr|^2/dt): negligible where the flow is nearly
    uniform over a support, an added viscosity in a sheared internal flow.

Usage
    Dictionary \c shifting of constant/sphProperties:
    \verbatim
    shifting { type fickian; A 2; maxShift 0.1; }
    \endverbatim
    \table
        Property | Description                                   | Required | Default
        type     | none, fickian, deltaPlus or transportVelocity | yes |
        consistent | correct u and rho for the shift            | no  | no (transportVelocity: yes)
        A        | diffusion coefficient D = A h U dt [-]        | no  | 2 (deltaPlus 4)
        velocity | U: 'local' |u_i| (Lind) or 'max' max |u| (so
                   that stagnation regions are shifted too)      | no  | max
        R        | anti-clustering weight (deltaPlus only)       | no  | 0.2
        maxShift | largest shift per step over dx [-]            | no  | 0.1
        gammaInterior | Gamma above which the full shift applies  | no  | 0.95
        gammaSurface  | Gamma below which nothing is shifted      | no  | 0.75 (deltaPlus 0)
        closePairRadius | see deltaPlusShifting (deltaPlus only)  | no  | 0.8
    \endtable

SourceFiles
    particleShifting.C
    particleShiftingNew.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_particleShifting_H
#define SPH_particleShifting_H

#include "dictionary.H"
#include "wordList.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "particleSet.H"
#include "freeSurfaceThresholds.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- What one shift needs besides the particles
struct shiftingStep
{
    //- Time step [s], smoothing length and spacing [m]
    scalar dt;
    scalar h;
    scalar dx;
    //- Largest fluid speed [m/s] (the 'max' velocity)
    scalar Umax;
    //- Reference density [kg/m^3] and speed of sound [m/s] (the transport
    //  velocity's background pressure)
    scalar rho0;
    scalar c0;
};


class particleShifting
{
protected:

    //- The model's dictionary (kept for error messages)
    const dictionary& dict_;

    //- Coefficient A of D = A h |u| dt
    scalar A_;

    //- Largest shift per step over dx
    scalar maxShift_;

    scalar gammaInterior_;

    scalar gammaSurface_;

    //- Use the largest speed (true) or the particle's own speed (false)
    bool globalVelocity_;

    //- Correct the velocity and density for the shift
    bool consistent_;

    //- The displacement law for the shift gradient gS (grad Gamma, or
    //  delta-plus's grad Gamma + R G) and the close-pair gradient close
    //  (nullptr: none), dr_i = -coeff(i) gS_i, with the corrections of a
    //  consistent shift (particleShiftingI.H)
    template<int D, class Coefficient>
    void displace
    (
        particleSet<D>& ps,
        const shiftingStep& step,
        const std::vector<Vec<D>>& gS,
        const std::vector<Vec<D>>* close,
        const Coefficient& coeff
    ) const;

    //- dr_i = -A h U dt gS_i with U = max |u| or |u_i|
    template<int D>
    void displace
    (
        particleSet<D>& ps,
        const shiftingStep& step,
        const std::vector<Vec<D>>& gS,
        const std::vector<Vec<D>>* close
    ) const;


public:

    //- Runtime type information
    TypeName("particleShifting");

    declareRunTimeSelectionTable
    (
        autoPtr,
        particleShifting,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        //- Read A (default defaultA) and, with antiClustering, R
        //- The common entries, with the model's defaults of A and
        //  gammaSurface
        particleShifting
        (
            const dictionary& dict,
            const scalar defaultA = 2,
            const scalar defaultGammaSurface = freeSurface::kernelSumSurface,
            const bool defaultConsistent = false
        );

        //- Select from the 'type' entry of dict; an unknown name is a
        //  FatalIOError listing the valid names
        static autoPtr<particleShifting> New(const dictionary& dict);


    virtual ~particleShifting() = default;


    // Member Functions

        //- Identity for the compile-time dispatch
        //- The kernel sums (Gamma, grad Gamma, kernelSumsTerm) are needed
        //  in the rate loop
        virtual bool needsKernelSums() const { return false; }

        //- Move the fluid particles by the shifting displacement (after the
        //  step; the rates' kernel sums of its last evaluation)
        virtual void shift(particleSet<2>& ps, const shiftingStep& step) const;
        virtual void shift(particleSet<3>& ps, const shiftingStep& step) const;

        //- The entries its dictionary may hold: any other is refused by
        //  New() (a misspelled keyword must not leave a default in use)
        virtual wordList entries() const;

        const dictionary& dict() const { return dict_; }


        scalar A() const { return A_; }

        bool globalVelocity() const { return globalVelocity_; }

        //- The velocity and density are corrected for the shift (the rate
        //  loop gathers their gradients, shiftCorrectionTerm)
        bool consistent() const { return consistent_; }

        //- Weight of the anti-clustering term (0 unless deltaPlus)
        scalar maxShift() const { return maxShift_; }
        scalar gammaInterior() const { return gammaInterior_; }
        scalar gammaSurface() const { return gammaSurface_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif
