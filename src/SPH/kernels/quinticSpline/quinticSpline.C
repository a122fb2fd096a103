// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "quinticSpline.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace SPH
{
namespace kernels
{
    defineTypeNameAndDebug(quinticSpline, 0);
    addToRunTimeSelectionTable(kernel, quinticSpline, dictionary);
}
}
}
