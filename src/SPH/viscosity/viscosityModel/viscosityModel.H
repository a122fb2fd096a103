/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::viscosityModel

Description
    Viscous term of the momentum equation.  Each model holds its parameters
    and, in its folder, its pair term (<model>Term.H: the formula, compiled
    into the fused rate loop, src/SPH/pairLoop); 'none' adds no work to that
    loop.  The models the loop is instantiated for are listed in
    viscosityTypes.H.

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

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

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

class viscosityModel
{
protected:

    //- The model's dictionary (kept for error messages)
    const dictionary& dict_;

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

        //- The entries its dictionary may hold: any other is refused by
        //  New() (a misspelled keyword must not leave a default in use)
        virtual wordList entries() const;

        const dictionary& dict() const { return dict_; }


        //- Largest stable time step of the term for smoothing length h
        //  [s] (GREAT: no limit of its own)
        virtual scalar maxDeltaT(const scalar h) const;

        //- Force of the fluid on the wall particles (sphForces) includes
        //  this term
        virtual bool viscous() const { return true; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif
