/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::renormalisationTerm

Description
    The renormalisation matrix of the kernel gradient (Bonet & Lok, Comput.
    Methods Appl. Mech. Engrg. 180 (1999) 97-115) over every neighbour:

        M_i = sum_j grad_i W_ij (x) (x_j - x_i) V_j,   L_i = M_i^-1

    L_i grad_i W_ij makes the discrete gradient exact for linear fields.
    L_i is formed (invert) where |det M_i| > 0.1 (interior, next to walls);
    near a free surface M_i is singular-ish and 'corrected' stays false, so
    the corrections are not applied there.  The smallest eigenvalue of the
    symmetric part of M_i is the free-surface indicator of Marrone et al.
    (J. Comput. Phys. 229 (2010) 3652-3663): below
    freeSurface::matrixEigenvalue (0.75) a particle is within about one
    support of a free surface.  The kernel correction of the continuity and
    momentum terms and the tensile instability control read this term.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_renormalisationTerm_H
#define SPH_renormalisationTerm_H

#include "evaluationState.H"
#include "pairTerm.H"
#include "freeSurfaceThresholds.H"
#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- L = M^-1 for a well-conditioned M (|det M| > 0.1: interior and near
//  walls); false near free surfaces, where the correction is not applied
template<int D>
inline bool invertRenormalisation(const double M[D][D], double L[D][D])
{
    if (D == 2)
    {
        const double det = M[0][0]*M[1][1] - M[0][1]*M[1][0];
        if (!(std::abs(det) > 0.1)) return false;
        const double id = 1.0/det;
        L[0][0] = M[1][1]*id;
        L[1][1] = M[0][0]*id;
        L[0][1] = -M[0][1]*id;
        L[1][0] = -M[1][0]*id;
        return true;
    }
    const double det =
        M[0][0]*(M[1][1]*M[2][2] - M[1][2]*M[2][1])
      - M[0][1]*(M[1][0]*M[2][2] - M[1][2]*M[2][0])
      + M[0][2]*(M[1][0]*M[2][1] - M[1][1]*M[2][0]);
    if (!(std::abs(det) > 0.1)) return false;
    const double id = 1.0/det;
    for (int a = 0; a < 3; ++a)
    {
        for (int b = 0; b < 3; ++b)
        {
            // Cofactor transpose
            const int a1 = (b + 1)%3, a2 = (b + 2)%3;
            const int b1 = (a + 1)%3, b2 = (a + 2)%3;
            L[a][b] = (M[a1][b1]*M[a2][b2] - M[a1][b2]*M[a2][b1])*id;
        }
    }
    return true;
}


//- Smallest eigenvalue of the symmetric part of M (2x2 closed form; 3x3 by
//  the trigonometric solution of the characteristic cubic)
template<int D>
inline double minEigenvalue(const double M[D][D])
{
    if (D == 2)
    {
        const double a = M[0][0], d = M[1][1];
        const double b = 0.5*(M[0][1] + M[1][0]);
        const double m = 0.5*(a + d);
        return m - std::sqrt(std::max(0.25*(a - d)*(a - d) + b*b, 0.0));
    }
    double A[3][3];
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
            A[a][b] = 0.5*(M[a][b] + M[b][a]);
    const double p1 = A[0][1]*A[0][1] + A[0][2]*A[0][2] + A[1][2]*A[1][2];
    const double q = (A[0][0] + A[1][1] + A[2][2])/3.0;
    if (p1 < 1e-30)
    {
        return std::min(A[0][0], std::min(A[1][1], A[2][2]));
    }
    const double p2 =
        (A[0][0] - q)*(A[0][0] - q) + (A[1][1] - q)*(A[1][1] - q)
      + (A[2][2] - q)*(A[2][2] - q) + 2*p1;
    const double pp = std::sqrt(p2/6.0);
    double B[3][3];
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
            B[a][b] = (A[a][b] - (a == b ? q : 0.0))/pp;
    const double detB =
        B[0][0]*(B[1][1]*B[2][2] - B[1][2]*B[2][1])
      - B[0][1]*(B[1][0]*B[2][2] - B[1][2]*B[2][0])
      + B[0][2]*(B[1][0]*B[2][1] - B[1][1]*B[2][0]);
    const double rr = std::min(std::max(0.5*detB, -1.0), 1.0);
    const double phi = std::acos(rr)/3.0;
    // Eigenvalues q + 2 pp cos(phi + 2 pi k/3); the smallest is k = 1
    return q + 2*pp*std::cos(phi + 2.0*M_PI/3.0);
}


template<int D>
class renormalisationTerm
{
    bool invert_;

public:

    static constexpr bool needsW = false;
    static constexpr bool hasLanes = true;

    //- The upper triangle of M (its pair products are symmetric)
    template<class P>
    struct laneAccumulator
    {
        P M[D*(D + 1)/2];
    };

    struct accumulator
    {
        double M[D][D];
        double L[D][D];
        bool corrected;

        //- L_i v: the corrected form of a gradient sum v
        Vec<D> apply(const Vec<D>& v) const
        {
            Vec<D> c = Vec<D>::zero();
            for (int a = 0; a < D; ++a)
                for (int b = 0; b < D; ++b)
                    c[a] += L[a][b]*v[b];
            return c;
        }

        //- Within about one support of a free surface (Marrone et al.)
        bool nearSurface() const
        {
            return minEigenvalue<D>(M) < freeSurface::matrixEigenvalue;
        }
    };

    //- invert: form L_i (a kernel correction is on)
    renormalisationTerm(const evaluationState<D>&, const bool invert)
    :
        invert_(invert)
    {}

    inline void begin(const label, accumulator& acc) const
    {
        for (int a = 0; a < D; ++a)
            for (int b = 0; b < D; ++b)
                acc.M[a][b] = acc.L[a][b] = 0;
        acc.corrected = false;
    }

    inline void pair(accumulator& acc, const pairGeometry<D>& g) const
    {
        for (int a = 0; a < D; ++a)
            for (int b = 0; b < D; ++b)
                acc.M[a][b] -= g.FV*g.rij[a]*g.rij[b];
    }

    template<class G>
    SPH_LANE_INLINE void pairLanes
    (
        laneAccumulator<typename G::pack>& la,
        const accumulator&,
        const G& g
    ) const
    {
        typedef typename G::pack P;
        int k = 0;
        for (int a = 0; a < D; ++a)
        {
            const P Fa = g.FV*g.rij[a];
            for (int b = a; b < D; ++b) la.M[k++] -= Fa*g.rij[b];
        }
    }

    template<class P>
    SPH_LANE_INLINE void reduceLanes
    (
        accumulator& acc,
        const laneAccumulator<P>& la
    ) const
    {
        int k = 0;
        for (int a = 0; a < D; ++a)
        {
            for (int b = a; b < D; ++b)
            {
                const double m = laneSum(la.M[k++]);
                acc.M[a][b] += m;
                if (b != a) acc.M[b][a] += m;
            }
        }
    }

    template<class Sums>
    inline void finish
    (
        const label,
        accumulator& acc,
        const Sums&,
        particleRates<D>&
    ) const
    {
        if (invert_) acc.corrected = invertRenormalisation<D>(acc.M, acc.L);
    }
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
