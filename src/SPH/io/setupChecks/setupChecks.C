// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "setupChecks.H"
#include "ITstream.H"
#include "ListOps.H"
#include "StringStream.H"
#include <cfenv>
#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * * * fpeTrapPause * * * * * * * * * * * * * * //

Foam::SPH::setupChecks::fpeTrapPause::fpeTrapPause()
:
    saved_(fegetexcept())
{
    fedisableexcept(FE_ALL_EXCEPT);
}


Foam::SPH::setupChecks::fpeTrapPause::~fpeTrapPause()
{
    // Flags raised while paused (an overflow in strtod) must not trap later
    std::feclearexcept(FE_ALL_EXCEPT);
    if (saved_ > 0)
    {
        feenableexcept(saved_);
    }
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

// The tokens of a primitive entry as written ("wendlandC2", "0.1 0.2")
Foam::string tokens(const Foam::entry& e)
{
    Foam::OStringStream os;
    Foam::ITstream& is = e.stream();
    forAll(is, i)
    {
        if (i) os << ' ';
        os << is[i];
    }
    return os.str();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

void Foam::SPH::setupChecks::checkEntries
(
    const dictionary& dict,
    const wordList& valid,
    const string& what
)
{
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if (!valid.found(key))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown entry '" << key << "'"
                << (what.empty() ? string() : string(" in " + what)).c_str()
                << " of " << dict.name() << nl
                << "Valid entries: " << flatOutput(valid)
                << exit(FatalIOError);
        }
    }
}


const Foam::dictionary& Foam::SPH::setupChecks::subDict
(
    const dictionary& dict,
    const word& key
)
{
    const dictionary* d = optionalSubDict(dict, key);
    if (!d)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' (a sub-dictionary { ... }) not found in "
            << dict.name() << exit(FatalIOError);
    }
    return *d;
}


const Foam::dictionary* Foam::SPH::setupChecks::optionalSubDict
(
    const dictionary& dict,
    const word& key
)
{
    const entry* e = dict.findEntry(key, keyType::LITERAL);
    if (!e)
    {
        return nullptr;
    }
    if (!e->isDict())
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' of " << dict.name()
            << " must be a sub-dictionary { ... }, found '"
            << tokens(*e).c_str() << "'" << exit(FatalIOError);
    }
    return &e->dict();
}


void Foam::SPH::setupChecks::allSubDicts
(
    const dictionary& dict,
    const string& what
)
{
    for (const entry& e : dict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << e.keyword() << "' of " << dict.name()
                << " must be a " << what.c_str()
                << " sub-dictionary { ... }, found '" << tokens(e).c_str() << "'"
                << exit(FatalIOError);
        }
    }
}


Foam::scalar Foam::SPH::setupChecks::spacing
(
    const dictionary& dict,
    const label dim
)
{
    const entry* e = dict.findEntry("dx", keyType::LITERAL);
    if (!e)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'dx' (particle spacing [m]) not found in " << dict.name()
            << exit(FatalIOError);
    }
    if (e->isDict())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'dx' (particle spacing [m]) of " << dict.name()
            << " must be a number, found a sub-dictionary"
            << exit(FatalIOError);
    }
    ITstream& is = e->stream();
    if (is.size() != 1 || !is[0].isNumber())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'dx' (particle spacing [m]) of " << dict.name()
            << " must be one finite positive number, found '" << tokens(*e).c_str()
            << "'"
            << exit(FatalIOError);
    }
    const scalar dx = is[0].number();
    // dx^D must be representable (the particle volume and mass)
    const scalar dxMax =
        std::pow(std::numeric_limits<scalar>::max(), 1.0/max(dim, 1))/10;
    if (!std::isfinite(dx) || !(dx > 0) || !(dx < dxMax))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'dx' (particle spacing [m]) of " << dict.name()
            << " must be finite, positive and below " << dxMax
            << " (dx^" << dim << " representable), found " << dx
            << exit(FatalIOError);
    }
    return dx;
}


double Foam::SPH::setupChecks::maxParticles(const dictionary& setupDict)
{
    const scalar m =
        setupDict.getOrDefault<scalar>("maxParticles", defaultMaxParticles);
    if (!std::isfinite(m) || !(m > 0))
    {
        FatalIOErrorInFunction(setupDict)
            << "Entry 'maxParticles' of " << setupDict.name()
            << " must be positive, found " << m << exit(FatalIOError);
    }
    return m;
}


void Foam::SPH::setupChecks::checkParticleCount
(
    const dictionary& dxDict,
    const scalar dx,
    const double count,
    const dictionary& setupDict,
    const string& what
)
{
    const double limit = maxParticles(setupDict);
    if (!(count <= limit))
    {
        FatalIOErrorInFunction(dxDict)
            << "Entry 'dx' = " << dx << " of " << dxDict.name()
            << " gives about " << count << ' ' << what.c_str()
            << ", more than maxParticles = " << limit
            << (setupDict.found("maxParticles") ? "" : " (the default)")
            << " of " << setupDict.name() << nl
            << "Nothing was allocated. Give a larger dx, or raise"
            << " maxParticles if the memory allows"
            << exit(FatalIOError);
    }
}


// ************************************************************************* //
