// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "equationOfState.H"
#include "error.H"
#include <cmath>
#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(equationOfState, 0);
    defineRunTimeSelectionTable(equationOfState, dictionary);
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::equationOfState::equationOfState(const dictionary& dict)
:
    dict_(dict),
    rho0_(dict.parent().get<scalar>("rho0")),
    c0_(dict.getOrDefault<scalar>("c0", 0)),
    Ma_(dict.getOrDefault<scalar>("Ma", 0)),
    pb_(dict.getOrDefault<scalar>("backgroundPressure", 0))
{
    if (!(rho0_ > 0))
    {
        FatalIOErrorInFunction(dict.parent())
            << "Entry 'rho0' must be positive, found " << rho0_
            << exit(FatalIOError);
    }
    if (!dict.found("c0") && !dict.found("Ma"))
    {
        FatalIOErrorInFunction(dict)
            << "Give the speed of sound 'c0' [m/s] or a target Mach number"
            << " 'Ma' in " << dict.dictName()
            << exit(FatalIOError);
    }
    if (dict.found("c0") && !(c0_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'c0' must be positive, found " << c0_
            << exit(FatalIOError);
    }
    if (dict.found("Ma") && !(Ma_ > 0 && Ma_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'Ma' must lie in (0, 1), found " << Ma_
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::SPH::equationOfState::resolveSoundSpeed
(
    const scalar gMag,
    const scalar H,
    const scalar U0
)
{
    const bool haveUref = dict_.found("Uref");
    const scalar Uref =
        haveUref
      ? dict_.get<scalar>("Uref")
      : std::max(std::sqrt(2*gMag*H), U0);
    const scalar dpMax =
        dict_.getOrDefault<scalar>("dpMax", rho0_*gMag*H);

    if (Ma_ > 0)
    {
        if (!(Uref > 0) && !(dpMax > 0))
        {
            FatalIOErrorInFunction(dict_)
                << "Cannot derive c0 from 'Ma': the scene has no gravity and"
                << " no initial motion; give 'Uref' or 'c0'"
                << exit(FatalIOError);
        }
        c0_ = (std::max(Uref, std::sqrt(dpMax/rho0_))/Ma_);
        Info<< "Speed of sound c0 = " << c0_ << " m/s from Ma = "
            << Ma_ << ", Uref = " << Uref << " m/s, dpMax = "
            << dpMax << " Pa" << endl;
    }
    else
    {
        const scalar c0 = c0_;
        if (c0 < 10*Uref*(1 - 1e-12) || c0*c0 < dpMax/rho0_*(1 - 1e-12))
        {
            FatalIOErrorInFunction(dict_)
                << "Speed of sound c0 = " << c0 << " m/s is too small for"
                << " the weakly-compressible limit (Mach <= 0.1): need"
                << " c0 >= 10 Uref = " << 10*Uref << " (Uref = " << Uref
                << " m/s" << (haveUref ? "" : ", from sqrt(2 g H)")
                << ") and c0 >= sqrt(dpMax/rho0_) = "
                << std::sqrt(dpMax/rho0_) << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::SPH::equationOfState::entries() const
{
    return wordList({"type", "c0", "Ma", "backgroundPressure", "Uref", "dpMax"});
}


