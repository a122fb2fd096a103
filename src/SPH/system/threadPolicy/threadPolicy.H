/*---------------------------------------------------------------------------*\
Namespace
    Foam::SPH::threadPolicy

Description
    How long an idle OpenMP thread spins before it sleeps.  GNU OpenMP
    (libgomp) spins for about 300,000 iterations at every barrier and at
    the end of every parallel loop before it yields the core.  When another
    process takes one of the cores, the thread that runs there is
    descheduled while its partners spin through their whole time slice at
    each of the dozen barriers of a step: a 2-thread run became 10-100 times
    slower than a 1-thread one on a machine with a busy core.  A short spin
    (GOMP_SPINCOUNT = spinCount) keeps the wake-up fast when the machine is
    quiet and yields the core soon when it is not (tests/benchmark/
    benchmark.py --busy; measured numbers in doc/benchmark.md).

    libgomp reads its environment once, when the library is loaded, so the
    policy cannot be changed from inside the process: apply() sets
    GOMP_SPINCOUNT and executes the application again (execv of
    /proc/self/exe with the same arguments), before anything else runs.
    It does nothing when the user chose a policy (OMP_WAIT_POLICY or
    GOMP_SPINCOUNT set), with one thread, or on a system without
    /proc/self/exe (then the run goes on with libgomp's default).

    describe() says, for the log, which policy is in force and who set it.

SourceFiles
    threadPolicy.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_threadPolicy_H
#define SPH_threadPolicy_H

#include "string.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace threadPolicy
{

//- Spin iterations of an idle thread before it sleeps
extern const char* const spinCount;

//- Set the spin count and execute the application again, unless the
//  environment already chose a policy; call first thing in main()
void apply(int argc, char* argv[]);

//- The policy in force, for the log
string describe();

} // End namespace threadPolicy
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
