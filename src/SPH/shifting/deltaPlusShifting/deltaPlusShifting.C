// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "deltaPlusShifting.H"
#include "particleShiftingI.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shiftingModels
{
    defineTypeNameAndDebug(deltaPlusShifting, 0);
    addToRunTimeSelectionTable(particleShifting, deltaPlusShifting, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::shiftingModels::deltaPlusShifting::deltaPlusShifting(const dictionary& dict)
:
    // Surface particles are shifted too (tangentially): the close-pair
    // repulsion is what keeps them from pairing up
    particleShifting(dict, 4, 0),
    R_(dict.getOrDefault<scalar>("R", 0.2)),
    closePairRadius_(dict.getOrDefault<scalar>("closePairRadius", 0.8))
{
    if (R_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'R' must be >= 0, found " << R_ << exit(FatalIOError);
    }
    if (closePairRadius_ < 0 || closePairRadius_ >= 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'closePairRadius' must be in [0, 1) (a fraction of dx),"
            << " found " << closePairRadius_ << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::SPH::shiftingModels::deltaPlusShifting::entries() const
{
    wordList names(particleShifting::entries());
    names.append(wordList({"R", "closePairRadius"}));
    return names;
}


void Foam::SPH::shiftingModels::deltaPlusShifting::shift
(
    particleSet<2>& ps,
    const shiftingStep& step
) const
{
    displace<2>
    (
        ps, step, ps.vectorField("shiftGradient"),
        closePairRadius_ > 0 ? &ps.vectorField("shiftCloseGradient") : nullptr
    );
}


void Foam::SPH::shiftingModels::deltaPlusShifting::shift
(
    particleSet<3>& ps,
    const shiftingStep& step
) const
{
    displace<3>
    (
        ps, step, ps.vectorField("shiftGradient"),
        closePairRadius_ > 0 ? &ps.vectorField("shiftCloseGradient") : nullptr
    );
}
