/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::sphBodies

Group
    grpSPHFunctionObjects

Description
    The moving walls' motion and loads (movingWalls of constant/sphProperties:
    prescribed and floating bodies): for each body its reference point (the
    centre of mass of a floating body, the rotation origin moved by the
    translation of a prescribed one), orientation, velocity, angular
    velocity, and the force and moment (about the reference point) of the
    fluid on its particles, from the same pair terms as the fluid's
    momentum equation and sphForces.  The weight of a floating body is not
    in the force.  In 2D the values are per unit depth.
    Output: postProcessing/\<name\>/\<startTime\>/\<body\>.dat, columns
    time (centre) angleZ [deg] (velocity) (omega) (force) (moment) (R), with
    angleZ the rotation about z (2D) and R the rotation from the start.

Usage
    system/controlDict:
    \verbatim
    functions
    {
        bodies
        {
            type            sphBodies;
            libs            (SPH);
            writeControl    timeStep;
            writeInterval   10;
        }
    }
    \endverbatim
    \table
        Property     | Description                       | Required | Default
        type         | sphBodies                         | yes |
        libs         | (SPH)                             | yes |
        writeAtStart | a row at the start time           | no  | yes
        log          | print the states                  | no  | yes
    \endtable
    A case without moving walls is an error (there is nothing to report).

See also
    Foam::functionObjects::sphFunctionObject
    Foam::SPH::movingWalls

SourceFiles
    sphBodies.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphBodies_H
#define functionObjects_sphBodies_H

#include "sphFunctionObject.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class sphBodies
:
    public sphFunctionObject
{
    // Private Data

        //- One file per body
        PtrList<OFstream> files_;


public:

    //- Runtime type information
    TypeName("sphBodies");

    sphBodies
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual ~sphBodies() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);
        virtual bool write();
};


} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
