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
