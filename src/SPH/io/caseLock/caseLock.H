/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::caseLock

Description
    One run per case: an exclusive lock on <case>/.sphFoam.lock, which
    holds the process id and host of the run that holds it.

    The lock is an advisory flock() on the file, so the kernel releases it
    when the process ends however it ends (a crash or kill -9 included): a
    lock file that nobody holds is stale and is taken over, with a note in
    the log.  A second run in a case that is running stops at once, before
    it reads or writes anything, naming the process that holds the case.
    The file is removed when the holder exits normally or through
    FatalError.

Usage
    \verbatim
    SPH::caseLock lock(args.path(), "sphFoam");
    \endverbatim

SourceFiles
    caseLock.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_caseLock_H
#define SPH_caseLock_H

#include "fileName.H"
#include "word.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class caseLock
{
    // Private Data

        fileName file_;
        int fd_;


public:

    // Constructors

        //- Lock casePath for application 'who'; FatalError if another
        //  process holds it
        caseLock(const fileName& casePath, const word& who);

        caseLock(const caseLock&) = delete;
        void operator=(const caseLock&) = delete;


    //- Destructor: unlock and remove the file
    ~caseLock();


    // Member Functions

        //- Release now (also called at exit)
        void release();

        //- The lock file's name within a case
        static const char* const fileName_;
};


} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
