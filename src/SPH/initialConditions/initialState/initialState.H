/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::initialState

Description
    The start state that the set-up utilities (sphSetParticles, sphPacking)
    write for sphFoam, from the particles' positions, types (0 fluid,
    1 wall) and regions:

      - U: the velocity of each particle's region (see
        Foam::SPH::regionInitialConditions; zero without one; on a wall
        region the wall velocity of the no-slip condition);
      - the speed of sound of the equation of state resolved (when it is
        derived from Ma) from g, the fluid's height along g and its largest
        initial speed;
      - p = p_b + rho0 |g| max(H - s, 0) (hydrostatic yes; s the height
        against g, H the free surface) + the region's own pressure (fluid
        regions: a Taylor-Green velocity's, the 'pressure' dictionary's);
      - rho = equationOfState::density(p), checked positive;
      - mass = rho dx^D (initial volumes dx^D).

    The entries 'hydrostatic' and 'freeSurface' are those of the set-up
    dictionary.

Usage
    \table
        Property    | Description                              | Required | Default
        hydrostatic | hydrostatic initial pressure and density  | no  | no
        freeSurface | free-surface height along -g [m]          | no  | fluid top + dx/2
    \endtable

SourceFiles
    initialState.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_initialState_H
#define SPH_initialState_H

#include "regionInitialConditions.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class initialState
{
    // Private Data

        bool hydrostatic_;
        bool anyFluid_;
        vectorField U_;
        scalarField p_;
        scalarField rho_;
        scalarField mass_;


public:

    // Constructors

        //- From the set-up dictionary (hydrostatic, freeSurface), the
        //  regions' initial conditions, the particles (positions, types,
        //  region indices), the equation of state (its c0 is resolved
        //  here), gravity, dx and the dimension
        initialState
        (
            const dictionary& setupDict,
            const UPtrList<regionInitialConditions>& regions,
            const UList<point>& pos,
            const labelUList& type,
            const labelUList& region,
            equationOfState& eos,
            const vector& g,
            const scalar dx,
            const label dim
        );


    // Member Functions

        bool hydrostatic() const { return hydrostatic_; }
        bool anyFluid() const { return anyFluid_; }

        const vectorField& U() const { return U_; }
        const scalarField& p() const { return p_; }
        const scalarField& rho() const { return rho_; }
        const scalarField& mass() const { return mass_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
