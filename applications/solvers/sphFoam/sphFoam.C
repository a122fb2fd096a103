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

Usage
    \b sphFoam [OPTIONS]

    Options:
      - \par -case \<dir\>    Case directory
      - \par -noFunctionObjects  Do not execute function objects

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "sphSystem.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Weakly-compressible SPH solver"
    );
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"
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
            sph->write();
        }

        sph->report(!runTime.run());
    }

    Info<< nl << "ExecutionTime = " << runTime.elapsedCpuTime() << " s"
        << "  ClockTime = " << runTime.elapsedClockTime() << " s"
        << nl << endl;

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
