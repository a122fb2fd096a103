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
#include <algorithm>
#include <numeric>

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

    // processor0 ... processor<N-1>, no gaps
    labelList numbers;
    for (const fileName& d : readDir(runTime.path(), fileName::DIRECTORY))
    {
        if (!d.startsWith("processor")) continue;
        label k = -1;
        if (!readLabel(d.substr(9), k) || k < 0)
        {
            FatalErrorInFunction
                << "Directory " << runTime.path()/d << " is not processor<N>"
                << exit(FatalError);
        }
        numbers.append(k);
    }
    if (numbers.empty())
    {
        FatalErrorInFunction
            << "Case " << runTime.path() << " has no processor directory"
            << exit(FatalError);
    }
    Foam::sort(numbers);
    forAll(numbers, k)
    {
        if (numbers[k] != k)
        {
            FatalErrorInFunction
                << "processor" << k << " is missing in " << runTime.path()
                << " (found processor" << numbers[k] << "; "
                << numbers.size() << " processor directories)"
                << exit(FatalError);
        }
    }
    const label nProcs = numbers.size();

    PtrList<Time> procTimes(nProcs);
    forAll(procTimes, k)
    {
        procTimes.set
        (
            k,
            new Time
            (
                Time::controlDictName,
                args.rootPath(),
                args.caseName()/("processor" + Foam::name(k))
            )
        );
    }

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

    SPH::cloudFields all;
    forAll(procTimes, k)
    {
        const fileName procCloud
        (
            procTimes[k].path()/timeName/SPH::cloudIO::cloudDir(cloudName)
        );
        if (!isFile(procCloud/"positions"))
        {
            FatalErrorInFunction
                << "processor" << k << " has no cloud " << cloudName
                << " at time " << timeName << " (" << procCloud << ")"
                << exit(FatalError);
        }
        all.append
        (
            SPH::cloudFields(procTimes[k], timeName, cloudName),
            "processor" + Foam::name(k) + "/" + timeName
        );
    }

    // In the order of the global ids; an id twice is an error
    const labelField& ids = all.labels("origId");
    labelList order(ids.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort
    (
        order.begin(), order.end(),
        [&](const label a, const label b) { return ids[a] < ids[b]; }
    );
    for (label i = 1; i < order.size(); ++i)
    {
        if (ids[order[i]] == ids[order[i - 1]])
        {
            FatalErrorInFunction
                << "Particle id " << ids[order[i]] << " is in two particles"
                << " of the processor directories at time " << timeName
                << exit(FatalError);
        }
    }

    const fileName writing(SPH::cloudIO::writingDir(runTime, timeName));
    if (isDir(runTime.path()/writing)) rmDir(runTime.path()/writing);
    mkDir(runTime.path()/writing);
    all.subset(order).write(runTime, writing, timeName, cloudName);
    const fileName uniformDir(procTimes[0].path()/timeName/"uniform");
    if (isDir(uniformDir)) cp(uniformDir, runTime.path()/writing);
    SPH::cloudIO::commit(runTime, timeName);

    Info<< "Reconstructed time " << timeName << ": " << order.size()
        << " particles from " << nProcs << " processor directories" << nl
        << "\nEnd\n" << endl;
    return 0;
}


// ************************************************************************* //
