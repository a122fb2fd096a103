#include "predictorCorrector.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace timeSchemes
{
    defineTypeNameAndDebug(predictorCorrector, 0);
    addToRunTimeSelectionTable(timeScheme, predictorCorrector, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::timeSchemes::predictorCorrector::predictorCorrector(const dictionary& dict)
:
    timeScheme(dict)
{}
