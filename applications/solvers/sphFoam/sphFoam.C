/*---------------------------------------------------------------------------*\
Application
    sphFoam

Group
    grpLagrangianSolvers

Description
    Weakly-compressible SPH solver (WCSPH) for free-surface and confined
    flows: continuity with constant masses, the symmetric pressure gradient,
    a barotropic equation of state, optional viscosity, delta-SPH density
    diffusion, solid walls (Adami et al. 2012 or dynamic particles) and
    periodic directions.

    The model is read from constant/sphProperties and constant/g, the
    particles from <startTime>/lagrangian/<cloudName>/ (see
    Foam::SPH::sphSystem for every entry).  Time control is OpenFOAM's:
    system/controlDict with startFrom, endTime, writeControl
    (adjustableRunTime hits write times exactly), writeInterval, writeFormat
    ascii|binary, writePrecision, adjustTimeStep, maxCo, maxDeltaT.

    Function objects (system/controlDict 'functions') run through Time's
    functionObjectList: they are constructed by the first runTime.run(),
    after the system has been initialised, and executed and written (each
    under its own executeControl/writeControl) by every later
    runTime.run(), i.e. after each step and its particle write, the last
    step included; then end() is called.  -noFunctionObjects disables
    them.  SPH's own: sphProbes, sphWaveGauges, sphForces, sphEnergy
    (libs (SPH); see src/SPH/functionObjects).

Usage
    \b sphFoam [OPTIONS]
    \b mpirun -np N sphFoam -parallel [OPTIONS]

    Options:
      - \par -case \<dir\>    Case directory
      - \par -parallel      Run on the processor directories of sphDecompose
        (see Foam::SPH::parallelDomain)
      - \par -noFunctionObjects  Do not execute function objects

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "threadPolicy.H"
#include "Time.H"
#include "sphSystem.H"
#include "cloudIO.H"
#include "sphCaseCheck.H"
#include "caseLock.H"
#include "dictionaryCheck.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    // Before anything else: it may execute the application again
    SPH::threadPolicy::apply(argc, argv);

    argList::addNote
    (
        "Weakly-compressible SPH solver"
    );

    #include "setRootCase.H"

    // One run per case, before anything is read or tidied
    if (Pstream::parRun() && !isDir(args.path()))
    {
        FatalErrorInFunction
            << "Rank " << Pstream::myProcNo() << " has no processor directory "
            << args.path() << ": decompose the case with sphDecompose for "
            << Pstream::nProcs() << " ranks" << exit(FatalError);
    }

    SPH::caseLock lock(args.path(), "sphFoam");

    // Tidy up after a run that was killed while writing, before Time picks
    // the latest time directory
    SPH::cloudIO::recover(args.path());
    if (Pstream::parRun())
    {
        SPH::cloudIO::recoverParallel(args.path(), args.globalPath());
    }

    // The time controls, before Time reads (and traps or loops on) them
    SPH::dictionaryCheck::checkControlDict(args.globalPath());

    #include "createTime.H"

    if (runTime.endTime().value() < runTime.value())
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "Entry 'endTime' " << runTime.endTime().value()
            << " is before the start time " << runTime.timeName()
            << exit(FatalIOError);
    }
    if (runTime.endTime().value() == runTime.value())
    {
        Info<< "The case is at endTime " << runTime.endTime().value()
            << " already (start time " << runTime.timeName() << "):"
            << " nothing to run; raise endTime to continue it." << nl << endl;
        return 0;
    }
    #include "createFields.H"

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        if (adjustTimeStep)
        {
            runTime.setDeltaT(sph->stableDeltaT());
        }

        // Do not step past endTime
        const scalar tEnd = runTime.endTime().value();
        if (runTime.value() + runTime.deltaTValue() > tEnd)
        {
            runTime.setDeltaT(tEnd - runTime.value(), false);
        }

        ++runTime;

        sph->evolve();

        if (runTime.writeTime())
        {
            sph->writeParticles();
        }

        // The last step (the test of Time::run(), which must not be called
        // here: each call executes the function objects)
        const bool last =
            runTime.value()
         >= runTime.endTime().value() - 0.5*runTime.deltaTValue();

        sph->report(last);
    }

    Info<< nl << "ExecutionTime = " << runTime.elapsedCpuTime() << " s"
        << "  ClockTime = " << runTime.elapsedClockTime() << " s"
        << nl << endl;

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
