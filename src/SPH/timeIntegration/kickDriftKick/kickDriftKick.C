#include "kickDriftKick.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace timeSchemes
{
    defineTypeNameAndDebug(kickDriftKick, 0);
    addToRunTimeSelectionTable(timeScheme, kickDriftKick, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::timeSchemes::kickDriftKick::kickDriftKick(const dictionary& dict)
:
    timeScheme(dict)
{}
