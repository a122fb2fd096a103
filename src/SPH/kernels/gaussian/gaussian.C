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
