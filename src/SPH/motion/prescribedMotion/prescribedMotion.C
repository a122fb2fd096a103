// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

#include "prescribedMotion.H"
#include "function1Coverage.H"
#include "quaternion.H"
#include "dictionaryCheck.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace bodyMotions
{
    defineTypeNameAndDebug(prescribed, 0);
    addToRunTimeSelectionTable(bodyMotion, prescribed, dictionary);
}
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- f, f' and f'' at t by differences over e: central where t - e is not
//  before tMin, one-sided (second order in f') at the start
template<class Type>
void differences
(
    const Foam::Function1<Type>& f,
    const Foam::scalar t,
    const Foam::scalar e,
    const Foam::scalar tMin,
    Type& f0,
    Type& f1,
    Type& f2
)
{
    f0 = f.value(t);
    if (!(e > 0))
    {
        f1 = Foam::Zero;
        f2 = Foam::Zero;
        return;
    }
    if (t - e >= tMin - 1e-12*e)
    {
        const Type fp(f.value(t + e));
        const Type fm(f.value(t - e));
        f1 = (fp - fm)/(2*e);
        f2 = (fp - 2*f0 + fm)/(e*e);
    }
    else
    {
        const Type fa(f.value(t + e));
        const Type fb(f.value(t + 2*e));
        f1 = (-3*f0 + 4*fa - fb)/(2*e);
        f2 = (f0 - 2*fa + fb)/(e*e);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::bodyMotions::prescribed::prescribed
(
    const word& name,
    const dictionary& dict,
    const label dim
)
:
    bodyMotion(name, dict, dim),
    origin_(Zero),
    axis_(0, 0, 1)
{
    // A misspelled entry before the checks of what is missing
    dictionaryCheck::allowOnly(dict, prescribed::entries());
    if (dict.found("translation"))
    {
        translation_ = Function1<vector>::New("translation", dict);
    }
    if (dict.found("rotation"))
    {
        dictionaryCheck::mustBeDict(dict, "rotation");
        const dictionary& rd = dict.subDict("rotation");
        dictionaryCheck::allowOnly
        (
            rd,
            {"origin", "axis", "angle", "angleCoeffs", "omega", "omegaCoeffs"}
        );
        origin_ = rd.get<point>("origin");
        axis_ = rd.get<vector>("axis");
        const scalar magAxis = mag(axis_);
        if (!(magAxis > VSMALL))
        {
            FatalIOErrorInFunction(rd)
                << "Entry 'axis' of the moving wall '" << name_
                << "' is zero: give the direction of the rotation axis"
                << exit(FatalIOError);
        }
        axis_ /= magAxis;
        if (dim == 2 && (mag(axis_.x()) > 1e-12 || mag(axis_.y()) > 1e-12))
        {
            FatalIOErrorInFunction(rd)
                << "Entry 'axis' of the moving wall '" << name_ << "' is "
                << axis_ << ": a 2D case rotates about z (axis (0 0 1))"
                << exit(FatalIOError);
        }
        const bool hasAngle = rd.found("angle");
        const bool hasOmega = rd.found("omega");
        if (hasAngle == hasOmega)
        {
            FatalIOErrorInFunction(rd)
                << "The rotation of the moving wall '" << name_ << "' needs"
                << " exactly one of 'angle' (theta(t) [rad]) and 'omega'"
                << " (dtheta/dt [rad/s])" << exit(FatalIOError);
        }
        if (hasAngle)
        {
            angle_ = Function1<scalar>::New("angle", rd);
        }
        else
        {
            omega_ = Function1<scalar>::New("omega", rd);
            // theta is omega's integral: a Function1 without one (sine,
            // square) is refused here, not at the first step
            const bool throwing = FatalError.throwExceptions(true);
            try
            {
                omega_->integrate(0, 1);
            }
            catch (const Foam::error&)
            {
                FatalError.throwExceptions(throwing);
                FatalIOErrorInFunction(rd)
                    << "Entry 'omega' of the moving wall '" << name_
                    << "': its Function1 type cannot be integrated for the"
                    << " angle; give 'angle' instead, or omega as a"
                    << " constant, table or polynomial" << exit(FatalIOError);
            }
            FatalError.throwExceptions(throwing);
        }
    }
    if (!translation_ && !angle_ && !omega_)
    {
        FatalIOErrorInFunction(dict)
            << "The moving wall '" << name_ << "' has neither 'translation'"
            << " nor 'rotation': give its motion (a fixed wall needs no"
            << " entry in movingWalls)" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::SPH::bodyMotion::rigidState
Foam::SPH::bodyMotions::prescribed::state
(
    const scalar t,
    const scalar e,
    const scalar tMin
) const
{
    rigidState s;
    s.origin = origin_;
    s.d = Zero;
    s.v = Zero;
    s.a = Zero;
    s.R = tensor::I;
    s.omega = Zero;
    s.alpha = Zero;
    if (translation_)
    {
        differences(*translation_, t, e, tMin, s.d, s.v, s.a);
    }
    if (angle_)
    {
        scalar theta, dtheta, ddtheta;
        differences(*angle_, t, e, tMin, theta, dtheta, ddtheta);
        s.R = quaternion(axis_, theta).R();
        s.omega = dtheta*axis_;
        s.alpha = ddtheta*axis_;
    }
    else if (omega_)
    {
        scalar w, dw, ddw;
        differences(*omega_, t, e, tMin, w, dw, ddw);
        // theta = int_0^t omega (OpenFOAM's table integration writes past
        // its weights for the empty interval at a table's first time)
        const scalar theta =
            t > 0 ? omega_->integrate(0, t)
          : t < 0 ? -omega_->integrate(t, 0)
          : 0;
        s.R = quaternion(axis_, theta).R();
        s.omega = w*axis_;
        s.alpha = dw*axis_;
    }
    return s;
}


void Foam::SPH::bodyMotions::prescribed::checkTimes
(
    const scalar tStart,
    const scalar tEnd
) const
{
    if (translation_)
    {
        checkCoverage(*translation_, dict_, owner(), tStart, tEnd);
        if (dim_ == 2)
        {
            // A translation out of the plane: sampled over the run
            const label nSamples = 1000;
            for (label k = 0; k <= nSamples; ++k)
            {
                const scalar t = tStart + (tEnd - tStart)*k/nSamples;
                const vector d(translation_->value(t));
                if (mag(d.z()) > 0)
                {
                    FatalIOErrorInFunction(dict_)
                        << "Entry 'translation' of the moving wall '" << name_
                        << "' moves it by " << d << " at t = " << t
                        << ": a 2D case moves in the x-y plane (z = 0)"
                        << exit(FatalIOError);
                }
            }
        }
    }
    if (angle_ || omega_)
    {
        const dictionary& rd = dict_.subDict("rotation");
        if (angle_) checkCoverage(*angle_, rd, owner(), tStart, tEnd);
        if (omega_) checkCoverage(*omega_, rd, owner(), tStart, tEnd);
    }
}


Foam::wordList Foam::SPH::bodyMotions::prescribed::entries() const
{
    wordList e(bodyMotion::entries());
    e.append(wordList({"translation", "translationCoeffs", "rotation"}));
    return e;
}


// ************************************************************************* //
