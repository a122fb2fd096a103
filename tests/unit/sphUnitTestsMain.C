/*---------------------------------------------------------------------------*\
Application
    sphUnitTests

Description
    GoogleTest unit tests of libSPH: kernels, lattice sums (Gamma, grad
    Gamma), discrete gradient/divergence/Laplacian, convergence, cell-list
    neighbour search against brute force (periodic included), input errors
    (FatalIOError messages) and the equations of state.

    OpenFOAM's FatalError and FatalIOError throw (Foam::error,
    Foam::IOerror) instead of aborting, so that the tests can catch them.

Usage
    sphUnitTests [--gtest_filter=...] [--gtest_brief=1]

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "error.H"
#include <gtest/gtest.h>

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);

    Foam::FatalError.throwExceptions();
    Foam::FatalIOError.throwExceptions();

    return RUN_ALL_TESTS();
}
