// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "cubicSpline.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace SPH
{
namespace kernels
{
    defineTypeNameAndDebug(cubicSpline, 0);
    addToRunTimeSelectionTable(kernel, cubicSpline, dictionary);
}
}
}
