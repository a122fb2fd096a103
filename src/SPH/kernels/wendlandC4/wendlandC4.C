// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "wendlandC4.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace SPH
{
namespace kernels
{
    defineTypeNameAndDebug(wendlandC4, 0);
    addToRunTimeSelectionTable(kernel, wendlandC4, dictionary);
}
}
}
