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
    ),
    nonReflecting_(dict.lookupOrDefault<bool>("nonReflecting", false)),
    lInf_(0),
    t1_(Zero),
    t2_(Zero)
{
    if (dict.found("profile"))
    {
        profile_.reset
        (
            new positionExpression
            (
                dict, "profile", false,
                "the outlet pressure profile of open boundary " + name
            )
        );
    }
    if (nonReflecting_)
    {
        if (!dict.found("lInf"))
        {
            FatalIOErrorInFunction(dict)
                << "The open boundary '" << name << "' has 'nonReflecting"
                << " yes' and no 'lInf': give the relaxation length of the"
                << " outlet's pressure [m] (about 10 times the domain's"
                << " length)" << exit(FatalIOError);
        }
        lInf_ = dict.get<scalar>("lInf");
        if (!(lInf_ > 0) || !std::isfinite(lInf_))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'lInf' of the open boundary '" << name << "' must"
                << " be a positive length [m], found " << lInf_
                << exit(FatalIOError);
        }
    }
    else if (dict.found("lInf"))
    {
        FatalIOErrorInFunction(dict)
            << "The open boundary '" << name << "' gives 'lInf' but not"
            << " 'nonReflecting yes': lInf is the relaxation length of the"
            << " non-reflecting outlet" << exit(FatalIOError);
    }

    // Directions across the plane (2D: in the x-y plane)
    if (dim == 2)
    {
        t1_ = vector(-normal_.y(), normal_.x(), 0);
    }
    else
    {
        const vector a
        (
            mag(normal_.x()) < 0.6 ? vector(1, 0, 0) : vector(0, 1, 0)
        );
        t1_ = normal_ ^ a;
        t1_ /= mag(t1_);
        t2_ = normal_ ^ t1_;
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

std::pair<Foam::label, Foam::label>
Foam::SPH::openBoundaries::pressureOutlet::bin(const point& x) const
{
    const scalar dx = thickness_/layers_;
    const vector r(x - origin_);
    return
    {
        label(std::floor((r & t1_)/dx)),
        dim_ == 2 ? 0 : label(std::floor((r & t2_)/dx))
    };
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::SPH::openBoundaries::pressureOutlet::impose
(
    const UList<point>& x,
    const scalar t,
    const scalar dt,
    const scalar rho0,
    const scalar c0,
    const UList<mirrorState>& m,
    vectorField& U,
    scalarField& p
)
{
    const scalar pt = p_->value(t);
    forAll(x, i)
    {
        const mirrorState& s = m[i];
        U[i] = s.U + (linear_ ? ((x[i] - s.x) & s.gradU) : vector::zero);
        if (dim_ == 2) U[i].z() = 0;
    }
    // The outlet's pressure at the particles and at their points of the
    // plane
    pointField xPlane(x.size());
    forAll(x, i) xPlane[i] = x[i] - distance(x[i])*normal_;
    scalarField pOut(x.size(), pt), pOutPlane(x.size(), pt);
    if (profile_)
    {
        pOut += profile_->scalarValues(x);
        pOutPlane += profile_->scalarValues(xPlane);
    }
    if (!nonReflecting_)
    {
        p = pOut;
        return;
    }

    // The outgoing invariant from the fluid; per bin its mean and the
    // mean of the fluid's incoming one (a new bin starts from it)
    const vector nOut(-normal_);
    const scalar rhoC = rho0*c0;
    struct sums { scalar outgoing = 0, incoming = 0, target = 0; label n = 0; };
    std::map<std::pair<label, label>, sums> binSums;
    scalarField outgoing(x.size(), 0);
    forAll(x, i)
    {
        const mirrorState& s = m[i];
        if (!s.found) continue;
        // R+ at the particle: linear from the mirror point (the value the
        // outgoing wave had at the plane a moment before)
        const vector r(x[i] - s.x);
        const scalar un = (s.U + (r & s.gradU)) & nOut;
        const scalar pl = s.p + (r & s.gradP);
        outgoing[i] = pl + rhoC*un;
        // ... and at the plane, where the relaxation holds the pressure
        // (the buffer's mean would differ by grad p times half its depth)
        const vector rp(distance(x[i])*normal_);
        const scalar unp = (s.U + (rp & s.gradU)) & nOut;
        const scalar pp = s.p + (rp & s.gradP);
        sums& b = binSums[bin(x[i])];
        b.outgoing += pp + rhoC*unp;
        b.incoming += pp - rhoC*unp;
        b.target += pOutPlane[i];
        ++b.n;
    }

    // dR-/dt = -K (p - p_out) with p = (R+ + R-)/2, implicit in R-
    const scalar Kdt = dt*c0/lInf_;
    for (const auto& kv : binSums)
    {
        const sums& b = kv.second;
        auto it = incoming_.find(kv.first);
        if (it == incoming_.end())
        {
            incoming_[kv.first] = b.incoming/b.n;
        }
        else if (dt > 0)
        {
            const scalar meanOut = b.outgoing/b.n;
            it->second =
                (it->second - Kdt*(0.5*meanOut - b.target/b.n))
               /(1 + 0.5*Kdt);
        }
    }

    forAll(x, i)
    {
        if (!m[i].found)
        {
            p[i] = pOut[i];
            continue;
        }
        const scalar Rin = incoming_[bin(x[i])];
        p[i] = 0.5*(outgoing[i] + Rin);
        const scalar un = 0.5*(outgoing[i] - Rin)/rhoC;
        U[i] += (un - (U[i] & nOut))*nOut;
        if (dim_ == 2) U[i].z() = 0;
    }
}


void Foam::SPH::openBoundaries::pressureOutlet::writeState
(
    dictionary& dict
) const
{
    if (!nonReflecting_) return;
    labelList bins(2*incoming_.size());
    scalarList values(incoming_.size());
    label k = 0;
    for (const auto& kv : incoming_)
    {
        bins[2*k] = kv.first.first;
        bins[2*k + 1] = kv.first.second;
        values[k++] = kv.second;
    }
    dict.add("bins", bins);
    dict.add("incoming", values);
}


void Foam::SPH::openBoundaries::pressureOutlet::readState
(
    const dictionary& dict
)
{
    if (!nonReflecting_ || !dict.found("incoming")) return;
    const labelList bins(dict.get<labelList>("bins"));
    const scalarList values(dict.get<scalarList>("incoming"));
    incoming_.clear();
    forAll(values, k)
    {
        incoming_[{bins[2*k], bins[2*k + 1]}] = values[k];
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
    e.append
    (
        wordList
        (
            {"p", "pCoeffs", "profile", "extrapolation", "nonReflecting", "lInf"}
        )
    );
    return e;
}


// ************************************************************************* //
