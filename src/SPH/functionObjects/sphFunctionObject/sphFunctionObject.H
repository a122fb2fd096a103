/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::sphFunctionObject

Group
    grpSPHFunctionObjects

Description
    Base of the SPH function objects (sphProbes, sphWaveGauges, sphForces,
    sphEnergy): a timeFunctionObject and a writeFile that finds the SPH
    system of sphFoam in the Time registry (Foam::SPH::sphSystem, name
    "sphSystem") and samples it in write().  execute() does nothing, as in
    OpenFOAM's probes: the sampling cost is paid at the write times only.

    Like every function object they are run by Time's functionObjectList:
    constructed at the first runTime.run() of sphFoam (after the system has
    been initialised), then written under their writeControl/writeInterval
    at every later runTime.run(), i.e. after each step, the last included.
    Output goes to postProcessing/\<name\>/\<startTime\>/.

Usage
    Entries common to the SPH function objects (besides those of every
    function object: type, libs, writeControl, writeInterval, timeStart,
    timeEnd, enabled, log):
    \table
        Property     | Description                            | Required | Default
        libs         | (SPH): the library of the SPH function objects | yes |
        writeAtStart | also write a row at the start time     | no  | yes
        writePrecision | digits of the values                 | no  | writePrecision of controlDict
        writeToFile  | write the file(s)                      | no  | yes
    \endtable

SourceFiles
    sphFunctionObject.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphFunctionObject_H
#define functionObjects_sphFunctionObject_H

#include "timeFunctionObject.H"
#include "writeFile.H"
#include "sphSystem.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class sphFunctionObject
:
    public timeFunctionObject,
    public writeFile
{
protected:

    //- Write a row at the start time (from the constructor)
    bool writeAtStart_;


    // Protected Member Functions

        //- The SPH system (FatalError outside sphFoam)
        const SPH::sphSystem& sph() const;

        //- A point of the dictionary as the system sees it (z = 0 in 2D)
        point planar(const point& p) const;

        //- Call write() at the start time if writeAtStart (the derived
        //  constructor calls this when it has read its entries)
        void writeStart();


public:

    sphFunctionObject
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual ~sphFunctionObject() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        //- Nothing: the sampling is done in write()
        virtual bool execute() { return true; }
};


} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
