/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::densityDiffusion

Description
    delta-SPH density diffusion added to the continuity equation:

        drho_i/dt += delta h c0 sum_j psi_ij.grad_i W_ij V_j     (fluid j only)

    'none' adds no work to the fused loop.

Usage
    Dictionary \c densityDiffusion of constant/sphProperties:
    \verbatim
    densityDiffusion { type antuono; delta 0.1; }
    \endverbatim
    \table
        Property | Description                                   | Required | Default
        type     | none, molteniColagrossi, antuono or fourtakas | yes      |
        delta    | diffusion coefficient [-]                     | no       | 0.1
    \endtable

SourceFiles
    densityDiffusion.C
    densityDiffusionNew.C

\*---------------------------------------------------------------------------*/

#ifndef SPH_densityDiffusion_H
#define SPH_densityDiffusion_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- Identities used for the compile-time dispatch of the pair loops
enum class diffusionKind
{
    none,
    molteniColagrossi,
    antuono,
    fourtakas
};


class densityDiffusion
{
protected:

    //- The model's dictionary (kept for error messages)
    const dictionary& dict_;

    //- Coefficient delta [-]
    scalar delta_;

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

        //- Identity for the compile-time dispatch
        virtual diffusionKind kind() const = 0;

        const dictionary& dict() const { return dict_; }


        //- Coefficient delta [-]
        scalar delta() const { return delta_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif
