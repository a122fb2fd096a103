// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
// The SPH model of the case: constant/sphProperties, constant/g and the
// particles of the start time, checked before the first step
autoPtr<SPH::sphSystem> sph(SPH::sphSystem::New(runTime));

// The pre-run check of the scene (as sphCheckCase prints it): the largest
// speed it can reach against c0, wall layers, particles that can leave the
// domain, the expected run time, the switches it needs.  After the settings
// are checked (above) and before the particles are read (below): its arrays
// are freed before the run's are taken
SPH::sphCaseCheck::report(runTime);

sph->initialise();

const bool adjustTimeStep =
    runTime.controlDict().getOrDefault<bool>("adjustTimeStep", true);

if (!adjustTimeStep && runTime.deltaTValue() > sph->stableDeltaT())
{
    WarningInFunction
        << "Fixed deltaT " << runTime.deltaTValue()
        << " exceeds the stable time step " << sph->stableDeltaT()
        << " (set adjustTimeStep yes)" << endl;
}
