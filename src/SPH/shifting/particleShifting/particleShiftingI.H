/*---------------------------------------------------------------------------*\
Description
    The displacement law of particleShifting (its header has the formula):

        dr_i = -A h U dt gS_i,    U = max |u| or |u_i|

    (or dr_i = -C_i gS_i for a model's own coefficient C_i) for fluid
    particles with Gamma_i >= gammaSurface; where Gamma_i <
    gammaInterior only its part tangential to the surface (normal from
    grad Gamma_i) and the normal part of the close-pair repulsion; |dr_i|
    at most maxShift dx.  A consistent shift then corrects u_i and rho_i
    with the gradients of shiftCorrectionTerm.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_particleShiftingI_H
#define SPH_particleShiftingI_H

#include "particleShifting.H"
#include "shiftCorrectionTerm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

template<int D, class Coefficient>
void Foam::SPH::particleShifting::displace
(
    particleSet<D>& ps,
    const shiftingStep& step,
    const std::vector<Vec<D>>& gS,
    const std::vector<Vec<D>>* close,
    const Coefficient& coeff
) const
{
    typedef Vec<D> vec;

    const label n = ps.nOwned;
    const std::vector<vec>& gG = ps.vectorField("gradGamma");
    const std::vector<double>& Gam = ps.scalarField("Gamma");
    const double maxShift = maxShift_*step.dx;
    const double gInt = gammaInterior_;
    const double gSurf = gammaSurface_;

    // The gradients of the consistent shift (shiftCorrectionTerm)
    const vec* gradU[3] = {nullptr, nullptr, nullptr};
    const vec* gradRho = nullptr;
    if (consistent_)
    {
        for (int k = 0; k < D; ++k)
        {
            gradU[k] = ps.vectorField(shiftGradUName(k)).data();
        }
        gradRho = ps.vectorField("shiftGradRho").data();
    }

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (ps.type[i] != fluidParticle || Gam[i] < gSurf) continue;
        const double Ci = coeff(i);
        vec dr = -Ci*gS[i];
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
                    dr -= (Ci*dot((*close)[i], gG[i])/g2)*gG[i];
                }
            }
        }
        const double l = mag(dr);
        if (l > maxShift) dr *= maxShift/l;
        ps.x[i] += dr;
        if (gradRho)
        {
            for (int k = 0; k < D; ++k) ps.U[i][k] += dot(gradU[k][i], dr);
            ps.rho[i] += dot(gradRho[i], dr);
        }
    }
}


template<int D>
void Foam::SPH::particleShifting::displace
(
    particleSet<D>& ps,
    const shiftingStep& step,
    const std::vector<Vec<D>>& gS,
    const std::vector<Vec<D>>* close
) const
{
    const double Ah = A_*step.h;
    const double dt = step.dt;
    const double Umax = step.Umax;
    const bool global = globalVelocity_;
    const Vec<D>* U = ps.U.data();
    displace<D>
    (
        ps, step, gS, close,
        [=](const label i) { return Ah*(global ? Umax : mag(U[i]))*dt; }
    );
}

#endif

// ************************************************************************* //
