// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

#include "pressureOutlet.H"
#include "function1Coverage.H"
#include "dictionaryCheck.H"
#include "Constant.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace openBoundaries
{
    defineTypeNameAndDebug(pressureOutlet, 0);
    addToRunTimeSelectionTable(openBoundary, pressureOutlet, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::openBoundaries::pressureOutlet::pressureOutlet
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const scalar dx,
    const scalar support
)
:
    openBoundary(name, dict, dim, dx, support),
    p_
    (
        dict.found("p")
      ? Function1<scalar>::New("p", dict)
      : autoPtr<Function1<scalar>>(new Function1Types::Constant<scalar>("p", 0))
    ),
    linear_
    (
        dictionaryCheck::isAlternative
        (
            dict, "extrapolation", "zeroGradient", "linear"
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::SPH::openBoundaries::pressureOutlet::impose
(
    const UList<point>& x,
    const scalar t,
    const UList<mirrorState>& m,
    vectorField& U,
    scalarField& p
) const
{
    p = p_->value(t);
    forAll(x, i)
    {
        const mirrorState& s = m[i];
        U[i] = s.U + (linear_ ? ((x[i] - s.x) & s.gradU) : vector::zero);
        if (dim_ == 2) U[i].z() = 0;
    }
}


void Foam::SPH::openBoundaries::pressureOutlet::checkTimes
(
    const scalar tStart,
    const scalar tEnd
) const
{
    checkCoverage
    (
        *p_, dict_, "the open boundary '" + name_ + "'", tStart, tEnd
    );
}


Foam::wordList Foam::SPH::openBoundaries::pressureOutlet::entries() const
{
    wordList e(openBoundary::entries());
    e.append(wordList({"p", "pCoeffs", "extrapolation"}));
    return e;
}


// ************************************************************************* //
