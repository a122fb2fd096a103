// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "threadPolicy.H"
#include <cstdlib>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

// * * * * * * * * * * * * * * * * * Data  * * * * * * * * * * * * * * * * * //

const char* const Foam::SPH::threadPolicy::spinCount = "10000";

namespace
{
// Set in the environment of the second execution: the policy is ours
const char* const markerName = "SPH_THREAD_POLICY";
}

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::SPH::threadPolicy::apply(int argc, char* argv[])
{
    if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT"))
    {
        return;
    }
    #ifdef _OPENMP
    if (omp_get_max_threads() < 2) return;
    #else
    return;
    #endif
    if (argc < 1 || ::access("/proc/self/exe", X_OK) != 0) return;

    ::setenv("GOMP_SPINCOUNT", spinCount, 1);
    ::setenv(markerName, spinCount, 1);
    ::execv("/proc/self/exe", argv);
    // Not executed again: go on with libgomp's default, and say so
    ::unsetenv("GOMP_SPINCOUNT");
    ::unsetenv(markerName);
}


Foam::string Foam::SPH::threadPolicy::describe()
{
    const char* policy = std::getenv("OMP_WAIT_POLICY");
    const char* spin = std::getenv("GOMP_SPINCOUNT");
    const char* ours = std::getenv(markerName);
    if (spin && ours && string(spin) == string(ours))
    {
        return string("GOMP_SPINCOUNT=") + spin
          + " (libSPH's default; set OMP_WAIT_POLICY or GOMP_SPINCOUNT"
            " to choose another)";
    }
    string s;
    if (policy) s += string("OMP_WAIT_POLICY=") + policy;
    if (spin) s += string(s.empty() ? "" : " ") + "GOMP_SPINCOUNT=" + spin;
    return s.empty() ? string("libgomp's default") : s + " (from the environment)";
}


// ************************************************************************* //
