// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "wendlandC2.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace SPH
{
namespace kernels
{
    defineTypeNameAndDebug(wendlandC2, 0);
    addToRunTimeSelectionTable(kernel, wendlandC2, dictionary);
}
}
}
