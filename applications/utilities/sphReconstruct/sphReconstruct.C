/*---------------------------------------------------------------------------*\
Application
    sphReconstruct

Group
    grpParallelUtilities

Description
    Puts the particles of a case decomposed by sphDecompose (or written by
    a decomposed run) back together, as reconstructPar does for a mesh:
    the clouds of processor0 ... processor<N-1> at the selected time
    become <time>/lagrangian/<cloud>/ of the case, the particles in the
    order of their global ids (origId), with processor0's <time>/uniform.
    The time directory is written into .<time>.writing and renamed into
    place when complete (an existing one is replaced).  A case decomposed
    and reconstructed gives back every field of every particle bitwise.

Usage
    \b sphReconstruct [-time t | -latestTime] [-case dir]

    Options:
      - \par -time \<t\>
        The time to reconstruct (default: the latest time of processor0)

    Errors, before anything is written: no processor directory, a gap in
    their numbers (processor0, 1, 3: processor2 is missing), a processor
    directory without the time or its cloud, clouds whose fields differ,
    a field of another size than the positions, the same id in two
    particles.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "OSspecific.H"
#include "cloudFields.H"
#include "cloudIO.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Reconstruct the particles of a decomposed sphFoam case"
        " (processor directories, as reconstructPar)"
    );
    argList::noParallel();
    argList::addOption("time", "t", "The time to reconstruct (default: latest)");
    argList::addBoolOption("latestTime", "Reconstruct the latest time (default)");

    #include "setRootCase.H"
    #include "createTime.H"

    IOdictionary sphDict
    (
        IOobject
        (
            "sphProperties", runTime.constant(), runTime,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    const word cloudName
    (
        sphDict.lookupOrDefault<word>("cloudName", "particles")
    );

    PtrList<Time> procTimes;
    SPH::cloudFields::processorTimes(args, procTimes);
    const label nProcs = procTimes.size();

    // The time: -time, else processor0's latest
    const word timeName
    (
        SPH::cloudFields::selectTime(procTimes[0].times(), args)
    );
    if (timeName.empty())
    {
        FatalErrorInFunction
            << "processor0 has no time directory "
            << args.getOrDefault<word>("time", "") << exit(FatalError);
    }

    const SPH::cloudFields all
    (
        SPH::cloudFields::gather(procTimes, timeName, cloudName)
    );

    const fileName writing(SPH::cloudIO::writingDir(runTime, timeName));
    if (isDir(runTime.path()/writing)) rmDir(runTime.path()/writing);
    mkDir(runTime.path()/writing);
    all.write(runTime, writing, timeName, cloudName);
    const fileName uniformDir(procTimes[0].path()/timeName/"uniform");
    if (isDir(uniformDir)) cp(uniformDir, runTime.path()/writing);
    SPH::cloudIO::commit(runTime, timeName);

    Info<< "Reconstructed time " << timeName << ": " << all.size()
        << " particles from " << nProcs << " processor directories" << nl
        << "\nEnd\n" << endl;
    return 0;
}


// ************************************************************************* //
