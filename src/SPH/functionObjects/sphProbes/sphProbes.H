/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::sphProbes

Group
    grpSPHFunctionObjects

Description
    Pressure, density and velocity of the fluid at given points, kernel
    interpolated and Shepard normalised from the fluid particles:

        f(x) = sum_j f_j W(x - x_j) V_j / sum_j W(x - x_j) V_j,  V_j = m_j/rho_j

    (wall particles excluded, so a point on a wall surface reads the fluid
    next to it).  A point with no fluid particle within the kernel support
    reads 0.

    Written in the text format of OpenFOAM's probes function object, one
    file per field: postProcessing/\<name\>/\<startTime\>/\<field\> with
    '# Probe i (x y z)' lines, a '# Probe 0 1 ...' and a '# Time' line,
    then one row 'time v0 v1 ...' per write (vectors as (x y z)).

Usage
    system/controlDict:
    \verbatim
    functions
    {
        probes
        {
            type            sphProbes;
            libs            (SPH);
            fields          (p rho U);
            points          ((1.61 0.003 0) (1.61 0.015 0));
            writeControl    runTime;        // first step at or after each
            writeInterval   0.0005;         // interval [s]
        }
    }
    \endverbatim

    \table
        Property     | Description                        | Required | Default
        type         | sphProbes                          | yes |
        libs         | (SPH)                              | yes |
        fields       | of p, rho, U                       | no  | (p)
        points       | probe locations [m] (2D: z ignored) | yes |
        writeControl | timeStep, runTime, adjustableRunTime, ... | no | timeStep
        writeInterval | steps or seconds                  | no  | 1
        writeAtStart | a row at the start time            | no  | yes
        writePrecision | digits                           | no  | 10
    \endtable

    writeControl adjustableRunTime makes the time step hit the write times
    (by up to the rounding of Time::adjustDeltaT above the stable step);
    runTime samples at the first step at or after each.

See also
    Foam::functionObjects::sphFunctionObject
    Foam::probes

SourceFiles
    sphProbes.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphProbes_H
#define functionObjects_sphProbes_H

#include "sphFunctionObject.H"
#include "OFstream.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class sphProbes
:
    public sphFunctionObject
{
    // Private Data

        wordList fields_;
        List<point> points_;
        PtrList<OFstream> files_;


    // Private Member Functions

        void createFiles();

public:

    //- Runtime type information
    TypeName("sphProbes");

    sphProbes
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual ~sphProbes() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        //- Sample and write a row to every field's file
        virtual bool write();
};


} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
