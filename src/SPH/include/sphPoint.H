/*---------------------------------------------------------------------------*\
Function
    Foam::SPH::toPoint, Foam::SPH::toVec

Description
    Between the particles' D-component vectors (Foam::SPH::Vec<D>) and
    OpenFOAM's 3-component point/vector of the dictionaries and the models
    (z = 0 in 2D).

SourceFiles
    (header only)

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_sphPoint_H
#define SPH_sphPoint_H

#include "sphVector.H"
#include "point.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D>
inline point toPoint(const Vec<D>& x)
{
    point p(Zero);
    for (int d = 0; d < D; ++d) p[d] = x[d];
    return p;
}

template<int D>
inline Vec<D> toVec(const vector& p)
{
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = p[d];
    return x;
}

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
