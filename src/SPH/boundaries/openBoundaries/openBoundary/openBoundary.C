// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

#include "openBoundary.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(openBoundary, 0);
    defineRunTimeSelectionTable(openBoundary, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::openBoundary::openBoundary
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const scalar dx,
    const scalar support
)
:
    name_(name),
    dict_(dict),
    dim_(dim),
    origin_(dict.get<point>("origin")),
    normal_(dict.get<vector>("normal")),
    thickness_(0),
    layers_(dict.getOrDefault<label>("layers", label(std::ceil(support/dx - 1e-9)))),
    limited_(dict.found("min") || dict.found("max")),
    lo_(dict.getOrDefault<point>("min", point::uniform(-GREAT))),
    hi_(dict.getOrDefault<point>("max", point::uniform(GREAT)))
{
    const scalar n = mag(normal_);
    if (!(n > 0) || (dim == 2 && normal_.z() != 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'normal' of the open boundary '" << name << "' must be"
            << " a non-zero vector" << (dim == 2 ? " in the x-y plane" : "")
            << ", found " << normal_ << exit(FatalIOError);
    }
    normal_ /= n;
    if (dim == 2) origin_.z() = 0;
    thickness_ = layers_*dx;
    if (thickness_ < support*(1 - 1e-9))
    {
        FatalIOErrorInFunction(dict)
            << "The buffer of the open boundary '" << name << "' is "
            << layers_ << " layers (" << thickness_ << " m) thick, thinner"
            << " than the kernel support " << support << " m: a fluid"
            << " particle at the boundary would miss neighbours.  Give"
            << " 'layers' " << label(std::ceil(support/dx - 1e-9))
            << " or more" << exit(FatalIOError);
    }
    if (limited_ && !(dict.found("min") && dict.found("max")))
    {
        FatalIOErrorInFunction(dict)
            << "The open boundary '" << name << "' gives one of 'min' and"
            << " 'max': give both (the box across the flow) or neither"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::SPH::openBoundary::across(const point& x) const
{
    if (!limited_) return true;
    for (label d = 0; d < dim_; ++d)
    {
        if (x[d] < lo_[d] || x[d] > hi_[d]) return false;
    }
    return true;
}


Foam::wordList Foam::SPH::openBoundary::entries() const
{
    return wordList({"type", "origin", "normal", "layers", "min", "max"});
}


// ************************************************************************* //
