/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::densityDiffusion

Description
    delta-SPH density diffusion added to the continuity equation:

        drho_i/dt += delta h c0 sum_j psi_ij.grad_i W_ij V_j     (fluid j only)

    'none' adds no work to the fused loop.  Each model's pair term is in its
    folder (<model>Term.H, on densityDiffusionTerm.H); the models the loops
    are instantiated for are listed in densityDiffusionTypes.H.

    Where the kernel support is cut by a free surface the term does not
    vanish at rest: the momentum balance of a particle with a truncated
    support needs a density that departs from the hydrostatic one in the
    outer two rows, and the term keeps removing it, so the particles there
    creep and jitter for as long as the run lasts (the hydrostatic tank's
    kinetic energy stays at 2-10e-9 m g H to t sqrt(g/H) = 200 instead of
    decaying; doc/stability/results.md).  With surfaceFade (G0 G1) the
    term of particle i is multiplied by

        f_i = min(max((Gamma_i - G0)/(G1 - G0), 0), 1),
        Gamma_i = sum_j W_ij V_j   (fluid and wall particles, j = i included)

    which is 1 inside the fluid and next to walls (Gamma about 1) and 0 in
    the outer rows of a free surface (a lattice's top row has Gamma 0.69,
    the second 0.93, the third 0.997 with Wendland C2 at h/dx 2).  The
    kernel sum is the one particle shifting accumulates; without shifting
    it is added to the pair loop.

Usage
    Dictionary \c densityDiffusion of constant/sphProperties:
    \verbatim
    densityDiffusion { type fourtakas; delta 0.1; surfaceFade (0.95 0.99); }
    \endverbatim
    \table
        Property | Description                                   | Required | Default
        type     | none, molteniColagrossi, antuono or fourtakas | yes      |
        delta    | diffusion coefficient [-]                     | no       | 0.1
        surfaceFade | (G0 G1): fade the term out where Gamma < G1, off below G0; 0 < G0 < G1 <= 1 | no | off
    \endtable

SourceFiles
    densityDiffusion.C
    densityDiffusionNew.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_densityDiffusion_H
#define SPH_densityDiffusion_H

#include "dictionary.H"
#include "wordList.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class densityDiffusion
{
protected:

    //- The model's dictionary (kept for error messages)
    const dictionary& dict_;

    //- Coefficient delta [-]
    scalar delta_;

    //- Kernel sums (G0 G1) of the free-surface fade; G1 = 0: no fade
    scalar fadeFrom_;
    scalar fadeTo_;

public:

    //- Runtime type information
    TypeName("densityDiffusion");

    declareRunTimeSelectionTable
    (
        autoPtr,
        densityDiffusion,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        explicit densityDiffusion(const dictionary& dict);

        //- Select from the 'type' entry of dict; an unknown name is a
        //  FatalIOError listing the valid names
        static autoPtr<densityDiffusion> New(const dictionary& dict);


    virtual ~densityDiffusion() = default;


    // Member Functions

        //- A model with a pre-pass (a neighbour pass before the rate
        //  loop) sets this and has a member template prePassTerm<D>
        static constexpr bool hasPrePass = false;

        //- The entries its dictionary may hold: any other is refused by
        //  New() (a misspelled keyword must not leave a default in use)
        virtual wordList entries() const;

        const dictionary& dict() const { return dict_; }


        //- Coefficient delta [-]
        scalar delta() const { return delta_; }

        //- Faded out near free surfaces (entry surfaceFade)
        bool surfaceFade() const { return fadeTo_ > 0; }

        //- Kernel sum below which the term is off
        scalar fadeFrom() const { return fadeFrom_; }

        //- Kernel sum above which the term is whole
        scalar fadeTo() const { return fadeTo_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif
