/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::viscosityModel

Description
    Viscous term of the momentum equation.  The pair term is compiled into the
    fused force loop for the selected kind; 'none' adds no work to that loop.

Usage
    Sub-dictionary \c viscosity of the \c fluid dictionary in
    constant/sphProperties:
    \verbatim
    viscosity { type artificial; alpha 0.02; }    // or
    viscosity { type laminar; nu 1e-6; }          // or
    viscosity { type none; }
    \endverbatim
    \table
        Property | Description                          | Required | Default
        type     | none, artificial or laminar          | yes      |
        alpha    | artificial viscosity coefficient [-] | artificial |
        nu       | kinematic viscosity [m^2/s]          | laminar  |
    \endtable

SourceFiles
    viscosityModel.C
    viscosityModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef SPH_viscosityModel_H
#define SPH_viscosityModel_H

#include "dictionary.H"
#include "wordList.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- Identities used for the compile-time dispatch of the pair loops
enum class viscosityKind
{
    none,
    artificial,
    laminar
};


class viscosityModel
{
protected:

    //- The model's dictionary (kept for error messages)
    const dictionary& dict_;

    //- Artificial viscosity coefficient alpha [-]
    scalar alpha_;

    //- Kinematic viscosity [m^2/s]
    scalar nu_;

public:

    //- Runtime type information
    TypeName("viscosityModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        viscosityModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        explicit viscosityModel(const dictionary& dict);

        //- Select from the 'type' entry of dict; an unknown name is a
        //  FatalIOError listing the valid names
        static autoPtr<viscosityModel> New(const dictionary& dict);


    virtual ~viscosityModel() = default;


    // Member Functions

        //- Identity for the compile-time dispatch
        virtual viscosityKind kind() const = 0;

        //- The entries its dictionary may hold: any other is refused by
        //  New() (a misspelled keyword must not leave a default in use)
        virtual wordList entries() const;

        const dictionary& dict() const { return dict_; }


        //- Artificial viscosity coefficient [-] (0 unless artificial)
        scalar alpha() const { return alpha_; }

        //- Kinematic viscosity [m^2/s] (0 unless laminar)
        scalar nu() const { return nu_; }

        //- eta^2/h^2 of the 1/(|x_ij|^2 + eta^2) factor: 0.01 for the
        //  artificial term (Monaghan's), 1e-4 for the laminar one, where
        //  eta only guards |x_ij| -> 0 (0.01 would lower the Laplacian by
        //  about 1.5 % at every resolution)
        scalar eta2OverH2() const
        {
            return kind() == viscosityKind::laminar ? 1e-4 : 0.01;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif
