/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::sphForces

Group
    grpSPHFunctionObjects

Description
    Force and moment that the fluid exerts on the wall particles inside a
    box: the sum over the wall particles w in the box and their fluid
    neighbours f of the pair force of the momentum equation of f on w,
    i.e. minus the force that those walls exert on the fluid,

        F_p = sum_w sum_f  m_f/rho_f (p_f + p_w) F_fw V_w x_fw
        F_v = sum_w sum_f  -m_f (viscous pair term of a_f due to w)

    with the kernel-gradient factor F_fw (grad W = F x), the wall pressure
    p_w, density and velocity of the wall condition (Adami: extrapolated
    from the fluid; dynamic: the wall particle's own), as in the last rate
    evaluation.  The viscous part is the artificial or laminar term of the
    model with the wall velocity (zero for 'none').  Moments are about
    CofR: M = sum_w (x_w - CofR) ^ F_w.  In 2D the values are per unit
    depth, and the moment has a z component only.

    The fluid at rest in a tank: the force on the whole tank is the weight
    of the fluid (the pair forces between fluid particles cancel exactly).
    Pairs across periodic boundaries are included through the halos of
    the last evaluation.

    Output (as OpenFOAM's forces):
    postProcessing/\<name\>/\<startTime\>/force.dat and moment.dat, rows
    'time (total) (pressure) (viscous)'.

Usage
    system/controlDict:
    \verbatim
    functions
    {
        wallForce
        {
            type            sphForces;
            libs            (SPH);
            min             (0.2286 0 -1);  // the box of the wall particles
            max             (0.25   1  1);
            CofR            (0.2286 0 0);   // moment centre
            writeControl    timeStep;
            writeInterval   10;
        }
    }
    \endverbatim

    \table
        Property     | Description                       | Required | Default
        type         | sphForces                         | yes |
        libs         | (SPH)                             | yes |
        min, max     | box of the wall particles [m] (2D: z ignored) | yes |
        CofR         | centre of the moments [m]         | no  | (0 0 0)
        writeAtStart | a row at the start time           | no  | yes
        log          | print force and moment            | no  | yes
    \endtable

See also
    Foam::functionObjects::sphFunctionObject
    Foam::functionObjects::forces

SourceFiles
    sphForces.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphForces_H
#define functionObjects_sphForces_H

#include "sphFunctionObject.H"
#include "boundBox.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class sphForces
:
    public sphFunctionObject
{
    // Private Data

        boundBox box_;
        point CofR_;
        autoPtr<OFstream> forceFile_;
        autoPtr<OFstream> momentFile_;

        void writeFileHeader(Ostream& os, const word& what);

public:

    //- Runtime type information
    TypeName("sphForces");

    sphForces
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual ~sphForces() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        virtual bool write();
};


} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
