/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::sphOpenBoundaries

Description
    The mass flux through each open boundary (Foam::SPH::openBoundarySet)
    and the fluid mass in the domain: at each write, for every boundary the
    mass that entered the domain through it since the start of the run
    (negative where it left), its rate over the last interval, and its
    buffer particles; and the domain's fluid mass (buffers excluded).
    Output: postProcessing/\<name\>/\<startTime\>/openBoundaries.dat, columns
    time domainMass, then per boundary massIn flux nBuffer [kg, kg/s; 2D:
    per unit depth].

Usage
    system/controlDict:
    \verbatim
    functions
    {
        fluxes
        {
            type            sphOpenBoundaries;
            libs            (SPH);
            writeControl    timeStep;
            writeInterval   100;
        }
    }
    \endverbatim
    \table
        Property     | Description                       | Required | Default
        type         | sphOpenBoundaries                 | yes |
        libs         | (SPH)                             | yes |
        writeAtStart | a row at the start time           | no  | yes
        log          | print the fluxes                  | no  | yes
    \endtable
    A case without open boundaries is an error (there is nothing to report).

SourceFiles
    sphOpenBoundaries.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphOpenBoundaries_H
#define functionObjects_sphOpenBoundaries_H

#include "sphFunctionObject.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class sphOpenBoundaries
:
    public sphFunctionObject
{
    // Private Data

        autoPtr<OFstream> file_;

        //- The masses and time of the last write (for the rates)
        List<scalar> lastMass_;
        scalar lastTime_;


public:

    //- Runtime type information
    TypeName("sphOpenBoundaries");

    sphOpenBoundaries
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual ~sphOpenBoundaries() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);
        virtual bool write();
};


} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
