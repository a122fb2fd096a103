/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::sphEnergy

Group
    grpSPHFunctionObjects

Description
    Energy budget of the fluid particles [J; J/m per unit depth in 2D]:

        kinetic    K = sum_f m_f |u_f|^2/2
        potential  P = -sum_f m_f g.x_f  -  P(start)   (full g of constant/g,
                                                       also while ramped)
        internal   I = sum_f m_f e(rho_f),  e(rho) = int_rho0^rho p/r^2 dr
                   exact for the barotropic equations of state:
                   linear: c0^2 (ln(rho/rho0) + rho0/rho - 1)
                           + pb (1/rho0 - 1/rho)
                   Tait:   B/(rho0 (gamma - 1)) ((rho/rho0)^(gamma-1) - 1)
                           - (B - pb)(1/rho0 - 1/rho),  B = rho0 c0^2/gamma
        total      E = K + P + I
        dissipated D = E(start) - E   (the decrease of the total)

    The dissipated energy is the energy the viscous and the density
    diffusion terms, the walls and the time integration have taken out
    since the start of this run: it is not the time integral of the work of
    the viscous and diffusion terms, which is not computed.  Without
    viscosity, diffusion, walls and gravity the semi-discrete scheme
    conserves K + I exactly (the symmetric pressure term and the
    continuity equation exchange energy pair by pair), so D measures the
    time-integration error there.  Particles removed at the domain
    boundary take their energy with them.

    Output: postProcessing/\<name\>/\<startTime\>/energy.dat, columns
    time kinetic potential internal total dissipated.

Usage
    system/controlDict:
    \verbatim
    functions
    {
        energy
        {
            type            sphEnergy;
            libs            (SPH);
            writeControl    timeStep;
            writeInterval   10;
        }
    }
    \endverbatim

    \table
        Property     | Description                       | Required | Default
        type         | sphEnergy                         | yes |
        libs         | (SPH)                             | yes |
        writeAtStart | a row at the start time           | no  | yes
        log          | print the budget                  | no  | yes
    \endtable

See also
    Foam::functionObjects::sphFunctionObject

SourceFiles
    sphEnergy.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphEnergy_H
#define functionObjects_sphEnergy_H

#include "sphFunctionObject.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class sphEnergy
:
    public sphFunctionObject
{
    // Private Data

        //- Potential and total energy at the start (construction)
        scalar potential0_;
        scalar total0_;

public:

    //- Runtime type information
    TypeName("sphEnergy");

    sphEnergy
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual ~sphEnergy() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        virtual bool write();
};


} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
