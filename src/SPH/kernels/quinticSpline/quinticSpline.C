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
