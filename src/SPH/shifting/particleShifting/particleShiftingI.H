/*---------------------------------------------------------------------------*\
Description
    The displacement law of particleShifting (its header has the formula):

        dr_i = -A h U dt gS_i,    U = max |u| or |u_i|

    for fluid particles with Gamma_i >= gammaSurface; where Gamma_i <
    gammaInterior only its part tangential to the surface (normal from
    grad Gamma_i) and the normal part of the close-pair repulsion; |dr_i|
    at most maxShift dx.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_particleShiftingI_H
#define SPH_particleShiftingI_H

#include "particleShifting.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

template<int D>
void Foam::SPH::particleShifting::displace
(
    particleSet<D>& ps,
    const shiftingStep& step,
    const std::vector<Vec<D>>& gS,
    const std::vector<Vec<D>>* close
) const
{
    typedef Vec<D> vec;

    const label n = ps.nOwned;
    const std::vector<vec>& gG = ps.vectorField("gradGamma");
    const std::vector<double>& Gam = ps.scalarField("Gamma");
    const double Ah = A_*step.h;
    const double maxShift = maxShift_*step.dx;
    const double gInt = gammaInterior_;
    const double gSurf = gammaSurface_;
    const bool global = globalVelocity_;
    const double Umax = step.Umax;
    const double dt = step.dt;

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (ps.type[i] != fluidParticle || Gam[i] < gSurf) continue;
        const double Ui = Ah*(global ? Umax : mag(ps.U[i]))*dt;
        vec dr = -Ui*gS[i];
        if (Gam[i] < gInt)
        {
            // Near the surface: only the part tangential to it, but the
            // repulsion of close pairs whole (deltaPlus): a pair aligned
            // with the normal is otherwise never separated
            const double g2 = magSqr(gG[i]);
            if (g2 > 0)
            {
                dr -= (dot(dr, gG[i])/g2)*gG[i];
                if (close)
                {
                    dr -= (Ui*dot((*close)[i], gG[i])/g2)*gG[i];
                }
            }
        }
        const double l = mag(dr);
        if (l > maxShift) dr *= maxShift/l;
        ps.x[i] += dr;
    }
}

#endif

// ************************************************************************* //
