/*---------------------------------------------------------------------------*\
Function
    Foam::SPH::wallSpin, Foam::SPH::wallSpinData

Description
    The rotation of a moving wall's body at a wall particle, for the
    no-slip ghost velocity of a turning wall: the body velocity at a point
    x near the wall particle w is u_w + omega x (x - x_w), so a fluid that
    turns with the body sees no shear (Adami's 2 u_w - u~ alone would give
    the ghost the velocity of a point as far inside the wall as the fluid
    centroid is outside it, not that of a rigid rotation: a slip of
    2 omega d at depth d).  The rates are the field omegaWall that
    Foam::SPH::movingWalls sets: in 2D its z component (a scalar per
    particle), in 3D a vector.

SourceFiles
    (header only)

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_wallSpin_H
#define SPH_wallSpin_H

#include "particleSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- The name of the field of the wall particles' rotation rates
inline const char* wallSpinField() { return "omegaWall"; }

//- The rotation rates of the wall particles (D == 2: one per particle,
//  D == 3: three), or null without moving walls
template<int D>
inline const double* wallSpinData(const particleSet<D>& ps)
{
    if constexpr (D == 2)
    {
        return ps.hasScalar(wallSpinField())
          ? ps.scalarField(wallSpinField()).data() : nullptr;
    }
    else
    {
        if (!ps.hasVector(wallSpinField())) return nullptr;
        const auto& f = ps.vectorField(wallSpinField());
        return f.empty() ? nullptr : f.data()->c;
    }
}

//- omega_i x r
template<int D>
inline Vec<D> wallSpin(const double* omega, const label i, const Vec<D>& r)
{
    Vec<D> s;
    if constexpr (D == 2)
    {
        const double w = omega[i];
        s[0] = -w*r[1];
        s[1] = w*r[0];
    }
    else
    {
        const double* w = omega + 3*i;
        s[0] = w[1]*r[2] - w[2]*r[1];
        s[1] = w[2]*r[0] - w[0]*r[2];
        s[2] = w[0]*r[1] - w[1]*r[0];
    }
    return s;
}

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
