/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::freeSurfaceDetection

Description
    Free-surface detection of Marrone, Colagrossi, Le Touze & Graziani
    (J. Comput. Phys. 229 (2010) 3652-3663) for the owned fluid particles:

      1. lambda_i, the smallest eigenvalue of the renormalisation matrix
         M_i = sum_j (x_i - x_j) (x) grad_i W_ij V_j  (fluid and wall j):
         about 1 inside the fluid, about 0.5 at a plane surface, about 0 for
         an isolated particle;
      2. lambda_i < lambdaSurface (0.2): on the surface; lambda_i >
         lambdaInterior (0.75): inside; in between, a scan of the kernel
         support: with the normal n_i = -M_i^-1 grad Gamma_i / |...| (pointing
         out of the fluid) and the point T = x_i + h n_i, particle i is on
         the surface unless some neighbour j lies in the umbrella region
             |x_ij| >= sqrt(2) h  and  |x_j - T| < h,   or
             |x_ij| <  sqrt(2) h  and  angle(n_i, x_j - x_i) < pi/4.

    Gives a surface flag (0 inside, 1 on the surface) and the unit normal for
    every owned fluid particle (zero normal for interior particles whose
    grad Gamma vanishes).  Wall particles count as fluid neighbours, so a
    wall is not a free surface.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef SPH_freeSurfaceDetection_H
#define SPH_freeSurfaceDetection_H

#include "particleSet.H"
#include "cellList.H"
#include "kernelDispatch.H"
#include <Eigen/Dense>
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D>
struct freeSurfaceResult
{
    std::vector<double> lambda;
    std::vector<std::uint8_t> surface;
    std::vector<Vec<D>> normal;
};


template<int D>
freeSurfaceResult<D> detectFreeSurface
(
    const particleSet<D>& ps,
    const cellList<D>& cells,
    const kernel& k,
    const double h,
    const double lambdaSurface = 0.2,
    const double lambdaInterior = 0.75
)
{
    typedef Vec<D> vec;
    typedef Eigen::Matrix<double, D, D> matrix;

    const label n = ps.nOwned;
    freeSurfaceResult<D> out;
    out.lambda.assign(n, 1.0);
    out.surface.assign(n, 0);
    out.normal.assign(n, vec::zero());

    visitKernel<D>
    (
        k, h,
        [&](const auto& K)
        {
            #pragma omp parallel for schedule(dynamic, 128)
            for (label i = 0; i < n; ++i)
            {
                if (ps.type[i] != fluidParticle) continue;
                matrix M;
                M.setZero();
                vec gG = vec::zero();
                cells.forNeighbours
                (
                    ps.x[i], ps.x,
                    [&](const label j, const vec& rij, const double r2)
                    {
                        if (j == i) return;
                        const double FV = K.F(std::sqrt(r2))*ps.m[j]/ps.rho[j];
                        gG += FV*rij;
                        for (int a = 0; a < D; ++a)
                            for (int b = 0; b < D; ++b)
                                M(a, b) += rij[a]*FV*rij[b];
                    }
                );
                // M as defined is sum x_ij (x) grad W V = -sum x_ji (x) ...:
                // its eigenvalues are -1 inside; use the positive form
                const matrix B = -M;
                Eigen::SelfAdjointEigenSolver<matrix> es(0.5*(B + B.transpose()));
                const double lambda = es.eigenvalues()(0);
                out.lambda[i] = lambda;

                // Normal out of the fluid: -B^-1 grad Gamma (or -grad Gamma
                // where B is singular)
                Eigen::Matrix<double, D, 1> g;
                for (int d = 0; d < D; ++d) g(d) = gG[d];
                Eigen::Matrix<double, D, 1> nn = -g;
                if (std::abs(B.determinant()) > 1e-6)
                {
                    nn = -B.inverse()*g;
                }
                const double nmag = nn.norm();
                vec ni = vec::zero();
                if (nmag > 1e-12/h)
                {
                    for (int d = 0; d < D; ++d) ni[d] = nn(d)/nmag;
                }
                out.normal[i] = ni;

                if (lambda < lambdaSurface)
                {
                    out.surface[i] = 1;
                    continue;
                }
                if (lambda > lambdaInterior || nmag <= 1e-12/h)
                {
                    continue;
                }

                // Scan of the umbrella region
                vec T = ps.x[i] + h*ni;
                bool covered = false;
                const double s2 = 2*h*h;
                const double cos45 = std::sqrt(0.5);
                cells.forNeighbours
                (
                    ps.x[i], ps.x,
                    [&](const label j, const vec& rij, const double r2)
                    {
                        if (j == i || covered) return;
                        const vec xji = -rij;
                        if (r2 >= s2)
                        {
                            if (magSqr(ps.x[j] - T) < h*h) covered = true;
                        }
                        else
                        {
                            const double c = dot(ni, xji)/std::sqrt(r2);
                            if (c > cos45) covered = true;
                        }
                    }
                );
                out.surface[i] = covered ? 0 : 1;
            }
        }
    );
    return out;
}


} // End namespace SPH
} // End namespace Foam

#endif
