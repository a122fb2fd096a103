// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "gaussian.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace SPH
{
namespace kernels
{
    defineTypeNameAndDebug(gaussian, 0);
    addToRunTimeSelectionTable(kernel, gaussian, dictionary);
}
}
}
