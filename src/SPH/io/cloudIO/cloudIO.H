/*---------------------------------------------------------------------------*\
Namespace
    Foam::SPH::cloudIO

Description
    Reading and writing of the particle fields of a time directory in the
    layout of OpenFOAM's lagrangian clouds, <time>/lagrangian/<cloud>/:

        positions   legacy Cloud<passiveParticle> format, always ascii with
                    17 significant digits (read by ParaView's OpenFOAM reader
                    and by foamToVTK; exact for restart):
                        N ( (x y z) celli ... )
        U, rho, ... IOField<scalar|vector|label> in the run's writeFormat
                    (ascii or binary) and writePrecision.

        uniform/lagrangian/<cloud>/cloudProperties
                    'geometry positions;' so that OpenFOAM's Cloud reads
                    the legacy positions (foamToVTK finds the particles in a
                    background mesh of the case).

    A time directory is written into a hidden sibling (.<time>.writing) and
    renamed into place when complete, so that a run killed while writing
    never leaves a half-written time directory behind.

SourceFiles
    cloudIO.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_cloudIO_H
#define SPH_cloudIO_H

#include "Time.H"
#include "IOField.H"
#include "vectorField.H"
#include "labelField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace cloudIO
{

//- Directory of the cloud relative to a time directory
fileName cloudDir(const word& cloudName);

//- Read the legacy positions file; FatalIOError if it is missing or bad
vectorField readPositions(const fileName& file);

//- Write a legacy positions file (ascii, 17 digits)
void writePositions
(
    const fileName& file,
    const vectorField& positions,
    const word& location
);

//- Does <instance>/lagrangian/<cloud>/<name> exist?
bool found
(
    const Time& runTime,
    const word& instance,
    const word& cloudName,
    const word& name
);

//- Read an IOField of the cloud at instance; FatalError naming the file if
//  it is missing and required; returns false if missing and not required
template<class Type>
bool readField
(
    const Time& runTime,
    const word& instance,
    const word& cloudName,
    const word& name,
    Field<Type>& field,
    const label expectedSize,
    const bool required
);

//- Write an IOField of the cloud into directory 'instance' (a path relative
//  to the case, such as the hidden writing directory) for time timeName
template<class Type>
void writeField
(
    const Time& runTime,
    const fileName& instance,
    const word& timeName,
    const word& cloudName,
    const word& name,
    const Field<Type>& field
);

//- Write the basic fields of a cloud (positions, U, rho, p, mass, type,
//  origId) into directory 'instance' (relative to the case) for timeName
void writeCloud
(
    const Time& runTime,
    const fileName& instance,
    const word& timeName,
    const word& cloudName,
    const vectorField& positions,
    const vectorField& U,
    const scalarField& rho,
    const scalarField& p,
    const scalarField& mass,
    const labelField& type,
    const labelField& origId
);

//- Name of the hidden directory a time directory is written into
fileName writingDir(const Time& runTime, const word& timeName);

//- Write <dir>/uniform/time for a restart from this time
void writeTimeDict
(
    const Time& runTime,
    const fileName& dir,
    const scalar value,
    const word& timeName,
    const label timeIndex,
    const scalar deltaT
);

//- Move the completed hidden directory into place as <case>/<timeName>
void commit(const Time& runTime, const word& timeName);

//- Before Time is constructed: remove the hidden directories of writes that
//  a killed run left unfinished (.<time>.writing), and put back a complete
//  time directory that was moved aside (.<time>.old) when its replacement
//  never arrived
void recover(const fileName& casePath);

//- A parallel run that starts from its latest time (collective, after
//  recover on each processor directory): the times that not every rank
//  has are removed, so that every rank starts from the latest time that
//  all wrote (a run stopped during a write commits some ranks' directories
//  and not the others')
void recoverParallel(const fileName& processorPath, const fileName& casePath);

//- A write of 'file' failed (errno as the failure left it): remove the
//  unfinished directory 'unfinished' (a .writing directory; nothing if
//  empty) and stop with the cause (e.g. "No space left on device") and the
//  free space of the file system.  The committed time directories are
//  untouched, so the last complete one stays usable.
void writeFailed
(
    const fileName& file,
    const fileName& unfinished,
    const string& writerMessage = string::null
);

} // End namespace cloudIO
} // End namespace SPH
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "cloudIOTemplates.C"
#endif

#endif
