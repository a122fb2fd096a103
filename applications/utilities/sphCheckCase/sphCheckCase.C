/*---------------------------------------------------------------------------*\
Application
    sphCheckCase

Group
    grpPreProcessingUtilities

Description
    Checks an sphFoam case before it runs, from the case alone
    (constant/sphProperties, constant/g, system/controlDict and the
    particles of the start time): the largest speed the scene can reach
    and its Mach number for the chosen c0, the wall layers against the
    kernel support, the particles that can leave the domain, the expected
    run time and the switches the scene needs (see Foam::SPH::sphCaseCheck,
    which sphFoam also runs at its start).  Each problem is a line that
    starts with "WARNING"; the last line is a one-line summary.

Usage
    \b sphCheckCase [OPTIONS]

    Options:
      - \par -case \<dir\>
        Case directory

      - \par -time \<time\>
        Check the particles of this time instead of the start time of
        system/controlDict

    Exit status: 0 without WARNING, 1 with one or more.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "sphCaseCheck.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Check an sphFoam case before it runs: largest speed and Mach"
        " number, wall layers, particles leaving the domain, run time,"
        " switches"
    );
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption
    (
        "time",
        "time",
        "Check the particles of this time (default: the start time)"
    );

    #include "setRootCase.H"
    #include "createTime.H"

    if (args.found("time"))
    {
        const word t(args.get<word>("time"));
        runTime.setTime(instant(readScalar(t), t), 0);
    }

    // Always checked (sphProperties' 'caseCheck no' only silences sphFoam)
    const SPH::sphCaseCheck check(runTime);
    check.write(Info);
    const label nWarnings = check.nWarnings();

    Info<< "End\n" << endl;

    // argList's destructor ends the process with UPstream::exit(0), which
    // would drop the status returned from main
    if (nWarnings)
    {
        UPstream::exit(1);
    }

    return 0;
}


// ************************************************************************* //
