// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

#include "velocityInlet.H"
#include "function1Coverage.H"
#include "dictionaryCheck.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace openBoundaries
{
    defineTypeNameAndDebug(velocityInlet, 0);
    addToRunTimeSelectionTable(openBoundary, velocityInlet, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::openBoundaries::velocityInlet::velocityInlet
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const scalar dx,
    const scalar support
)
:
    openBoundary(name, dict, dim, dx, support),
    linear_
    (
        !dictionaryCheck::isAlternative
        (
            dict, "extrapolation", "linear", "zeroGradient"
        )
    )
{
    const bool hasU = dict.found("U");
    if (hasU == dict.found("profile"))
    {
        FatalIOErrorInFunction(dict)
            << "The velocity inlet '" << name << "' needs exactly one of 'U'"
            << " (a Function1 of time) and 'profile' (an expression of x, y,"
            << " z)" << exit(FatalIOError);
    }
    if (hasU)
    {
        U_ = Function1<vector>::New("U", dict);
    }
    else
    {
        profile_.reset
        (
            new positionExpression
            (
                dict, "profile", true,
                "the inflow profile of open boundary " + name
            )
        );
        if (dict.found("scale"))
        {
            scale_ = Function1<scalar>::New("scale", dict);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::SPH::openBoundaries::velocityInlet::impose
(
    const UList<point>& x,
    const scalar t,
    const scalar,
    const scalar,
    const scalar,
    const UList<mirrorState>& m,
    vectorField& U,
    scalarField& p
)
{
    if (U_)
    {
        U = U_->value(t);
    }
    else
    {
        U = profile_->vectorValues(x);
        if (scale_) U *= scale_->value(t);
    }
    forAll(x, i)
    {
        const mirrorState& s = m[i];
        p[i] = s.p + (linear_ ? (s.gradP & (x[i] - s.x)) : 0);
    }
    if (dim_ == 2)
    {
        forAll(U, i)
        {
            if (U[i].z() != 0)
            {
                FatalIOErrorInFunction(dict_)
                    << "The velocity of the open boundary '" << name_
                    << "' is " << U[i] << " at " << x[i] << ": a 2D case's"
                    << " velocity has no z component" << exit(FatalIOError);
            }
        }
    }
}


void Foam::SPH::openBoundaries::velocityInlet::checkTimes
(
    const scalar tStart,
    const scalar tEnd
) const
{
    const string owner("the open boundary '" + name_ + "'");
    if (U_)
    {
        checkCoverage(*U_, dict_, owner, tStart, tEnd);
        const label nSamples = 1000;
        for (label k = 0; k <= nSamples; ++k)
        {
            const scalar t = tStart + (tEnd - tStart)*k/nSamples;
            const vector u(U_->value(t));
            if (dim_ == 2 && u.z() != 0)
            {
                FatalIOErrorInFunction(dict_)
                    << "Entry 'U' of the open boundary '" << name_ << "' is "
                    << u << " at t = " << t << ": a 2D case's velocity has"
                    << " no z component" << exit(FatalIOError);
            }
        }
    }
    if (scale_) checkCoverage(*scale_, dict_, owner, tStart, tEnd);
    if (profile_ && dim_ == 2)
    {
        const vector u(profile_->vectorValues(pointField(1, origin_))()[0]);
        if (u.z() != 0)
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'profile' of the open boundary '" << name_
                << "' gives " << u << " at " << origin_ << ": a 2D case's"
                << " velocity has no z component" << exit(FatalIOError);
        }
    }
}


Foam::wordList Foam::SPH::openBoundaries::velocityInlet::entries() const
{
    wordList e(openBoundary::entries());
    e.append
    (
        wordList
        ({
            "U", "UCoeffs", "profile", "scale", "scaleCoeffs", "extrapolation"
        })
    );
    return e;
}


// ************************************************************************* //
