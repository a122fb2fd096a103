/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::equationOfState

Description
    Barotropic equation of state p(rho) of the weakly-compressible model, with
    a reference density rho0 (entry of the parent \c fluid dictionary), a
    speed of sound c0 and an optional background pressure pb.  c0 is given, or
    derived from a target Mach number: c0 = max(Uref, sqrt(dpMax/rho0))/Ma
    (Uref and dpMax given or estimated from the scene: free-fall speed and
    hydrostatic head), so that c0 >= 10 Umax and >= sqrt(dpMax/rho0) for
    Ma = 0.1.

Usage
    Sub-dictionary \c equationOfState of the \c fluid dictionary:
    \verbatim
    equationOfState { type tait; gamma 7; c0 20; backgroundPressure 0; }
    equationOfState { type linear; Ma 0.1; Uref 2; }
    \endverbatim
    \table
        Property | Description                                  | Required | Default
        type     | linear or tait                                | yes |
        c0       | speed of sound [m/s]                         | c0 or Ma |
        Ma       | target Mach number [-] (c0 derived)          | c0 or Ma |
        Uref     | expected largest speed [m/s] (with Ma)       | no  | sqrt(2 g H)
        dpMax    | expected largest pressure difference [Pa]    | no  | rho0 g H
        backgroundPressure | pb [Pa]                            | no  | 0
        gamma    | Tait exponent [-] (tait)                     | no  | 7
    \endtable

SourceFiles
    equationOfState.C
    equationOfStateNew.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_equationOfState_H
#define SPH_equationOfState_H

#include "dictionary.H"
#include "wordList.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class equationOfState
{
protected:

    //- The model's dictionary (kept for error messages)
    const dictionary& dict_;

    //- Reference density [kg/m^3]
    scalar rho0_;

    //- Speed of sound [m/s] (0 until set when derived from Ma)
    scalar c0_;

    //- Target Mach number (0 when c0 is given)
    scalar Ma_;

    //- Background pressure [Pa]
    scalar pb_;

public:

    //- Runtime type information
    TypeName("equationOfState");

    declareRunTimeSelectionTable
    (
        autoPtr,
        equationOfState,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        explicit equationOfState(const dictionary& dict);

        //- Select from the 'type' entry of dict; an unknown name is a
        //  FatalIOError listing the valid names
        static autoPtr<equationOfState> New(const dictionary& dict);


    virtual ~equationOfState() = default;


    // Member Functions

        //- Identity for the compile-time dispatch
        //- Specific internal energy e(rho) = int_rho0^rho p(r)/r^2 dr
        //  [J/kg] (the energy budget of sphEnergy)
        virtual scalar internalEnergy(const scalar rho) const = 0;

        //- The entries its dictionary may hold: any other is refused by
        //  New() (a misspelled keyword must not leave a default in use)
        virtual wordList entries() const;

        const dictionary& dict() const { return dict_; }


        scalar rho0() const { return rho0_; }

        scalar c0() const { return c0_; }

        //- Target Mach number, 0 when c0 was given
        scalar Ma() const { return Ma_; }

        scalar backgroundPressure() const { return pb_; }

        //- Derive c0 from Ma, or check the given c0 against the
        //  weakly-compressible limit, for a scene with gravity |g|, fluid
        //  height H [m] along g and initial largest speed U0 [m/s]:
        //  Uref = max(sqrt(2 |g| H), U0) and dpMax = rho0 |g| H unless
        //  given; FatalIOError when c0 < 10 Uref or c0 < sqrt(dpMax/rho0)
        void resolveSoundSpeed
        (
            const scalar gMag,
            const scalar H,
            const scalar U0
        );

        //- Pressure [Pa] of density rho
        virtual scalar pressure(const scalar rho) const = 0;

        //- Density [kg/m^3] of pressure p (inverse)
        virtual scalar density(const scalar p) const = 0;

        //- p[i] = pressure(rho[i]) for i in [b, e), on the calling thread
        //  (each thread of a parallel region its own range)
        virtual void correct
        (
            const double* __restrict__ rho,
            double* __restrict__ p,
            const label b,
            const label e
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif
