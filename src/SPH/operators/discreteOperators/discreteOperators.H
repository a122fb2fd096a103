/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::discreteOperators

Description
    The discrete SPH operators of the lecture notes, for the owned particles
    i of a particleSet, summed over all neighbours j (halos included) with
    volumes V_j = m_j/rho_j and grad_i W_ij = F(r_ij) (x_i - x_j):

        Gamma_i        = sum_j W_ij V_j                    (self included)
        gradGamma_i    = sum_j grad_i W_ij V_j          (points into the fluid:
                         -grad Gamma points toward the void)
        <f>_i          = sum_j f_j W_ij V_j
        <grad f>_i     = sum_j (f_j - f_i) grad_i W_ij V_j  (difference form:
                         exact for constants; for linear f = a.x it gives
                         M_i a with M_i = sum_j (x_i - x_j) (x) grad_i W_ij V_j,
                         which is I only in the continuous limit: on a
                         lattice with h/dx = 1.3 Wendland C2 has |M - I| of
                         2.6e-2, at h/dx = 2 about 1e-3)
        <div u>_i      = sum_j (u_j - u_i).grad_i W_ij V_j
        <lap f>_i      = 2 sum_j (f_i - f_j) (x_ij.grad_i W_ij)/|x_ij|^2 V_j
                         (Morris, Fox & Zhu, J. Comput. Phys. 136 (1997))
        L_i            = [ sum_j grad_i W_ij (x_j - x_i)^T V_j ]^-1
        <grad f>^L_i   = L_i sum_j (f_j - f_i) grad_i W_ij V_j
                         (renormalised / kernel-gradient corrected gradient,
                         exact for linear f everywhere, surfaces included;
                         Randles & Libersky 1996, Bonet & Lok 1999)

    Each operator is one gathered neighbour pass, instantiated for the
    kernel selected at run time (visitKernel).

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef SPH_discreteOperators_H
#define SPH_discreteOperators_H

#include "particleSet.H"
#include "cellList.H"
#include "kernelDispatch.H"
#include <Eigen/Dense>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D>
class discreteOperators
{
public:

    typedef Vec<D> vec;
    typedef Eigen::Matrix<double, D, D> matrix;

private:

    const particleSet<D>& ps_;
    const cellList<D>& cells_;
    const kernel& kernel_;
    const double h_;

    //- Gathered pass: body(i, j, rij, r2, K) for every owned i and neighbour
    //  j != i; init(i) and finish(i) around it
    template<class Init, class Body, class Finish>
    void pass(Init&& init, Body&& body, Finish&& finish) const
    {
        visitKernel<D>
        (
            kernel_, h_,
            [&](const auto& K)
            {
                const label n = ps_.nOwned;
                #pragma omp parallel for schedule(static)
                for (label i = 0; i < n; ++i)
                {
                    auto acc = init(i, K);
                    cells_.forNeighbours
                    (
                        ps_.x[i], ps_.x,
                        [&](const label j, const vec& rij, const double r2)
                        {
                            if (j != i) body(acc, i, j, rij, r2, K);
                        }
                    );
                    finish(i, acc);
                }
            }
        );
    }

    double V(const label j) const { return ps_.m[j]/ps_.rho[j]; }

public:

    discreteOperators
    (
        const particleSet<D>& ps,
        const cellList<D>& cells,
        const kernel& k,
        const double h
    )
    :
        ps_(ps), cells_(cells), kernel_(k), h_(h)
    {}

    //- Gamma_i = sum_j W_ij V_j
    std::vector<double> Gamma() const
    {
        std::vector<double> out(ps_.nOwned);
        pass
        (
            [&](label i, const auto& K) { return K.W0()*V(i); },
            [&](double& a, label, label j, const vec&, double r2, const auto& K)
            { a += K.W(std::sqrt(r2))*V(j); },
            [&](label i, double a) { out[i] = a; }
        );
        return out;
    }

    //- grad Gamma_i = sum_j grad_i W_ij V_j
    std::vector<vec> gradGamma() const
    {
        std::vector<vec> out(ps_.nOwned);
        pass
        (
            [&](label, const auto&) { return vec::zero(); },
            [&](vec& a, label, label j, const vec& rij, double r2, const auto& K)
            { a += (K.F(std::sqrt(r2))*V(j))*rij; },
            [&](label i, const vec& a) { out[i] = a; }
        );
        return out;
    }

    //- Smoothed value <f>_i = sum_j f_j W_ij V_j
    std::vector<double> smoothed(const std::vector<double>& f) const
    {
        std::vector<double> out(ps_.nOwned);
        pass
        (
            [&](label i, const auto& K) { return f[i]*K.W0()*V(i); },
            [&](double& a, label, label j, const vec&, double r2, const auto& K)
            { a += f[j]*K.W(std::sqrt(r2))*V(j); },
            [&](label i, double a) { out[i] = a; }
        );
        return out;
    }

    //- Difference-form gradient sum_j (f_j - f_i) grad_i W_ij V_j
    std::vector<vec> gradient(const std::vector<double>& f) const
    {
        std::vector<vec> out(ps_.nOwned);
        pass
        (
            [&](label, const auto&) { return vec::zero(); },
            [&](vec& a, label i, label j, const vec& rij, double r2, const auto& K)
            { a += ((f[j] - f[i])*K.F(std::sqrt(r2))*V(j))*rij; },
            [&](label i, const vec& a) { out[i] = a; }
        );
        return out;
    }

    //- Divergence sum_j (u_j - u_i).grad_i W_ij V_j
    std::vector<double> divergence(const std::vector<vec>& u) const
    {
        std::vector<double> out(ps_.nOwned);
        pass
        (
            [&](label, const auto&) { return 0.0; },
            [&](double& a, label i, label j, const vec& rij, double r2, const auto& K)
            { a += dot(u[j] - u[i], rij)*K.F(std::sqrt(r2))*V(j); },
            [&](label i, double a) { out[i] = a; }
        );
        return out;
    }

    //- Morris Laplacian 2 sum_j (f_i - f_j) (x_ij.grad_i W_ij)/|x_ij|^2 V_j
    std::vector<double> laplacian(const std::vector<double>& f) const
    {
        std::vector<double> out(ps_.nOwned);
        pass
        (
            [&](label, const auto&) { return 0.0; },
            [&](double& a, label i, label j, const vec&, double r2, const auto& K)
            {
                // x_ij.grad_i W_ij / |x_ij|^2 = F
                a += 2.0*(f[i] - f[j])*K.F(std::sqrt(r2))*V(j);
            },
            [&](label i, double a) { out[i] = a; }
        );
        return out;
    }

    //- Renormalisation matrices L_i (identity where singular)
    std::vector<matrix> renormalisation() const
    {
        std::vector<matrix> out(ps_.nOwned);
        pass
        (
            [&](label, const auto&) { matrix M; M.setZero(); return M; },
            [&](matrix& M, label, label j, const vec& rij, double r2, const auto& K)
            {
                const double FV = K.F(std::sqrt(r2))*V(j);
                // grad_i W_ij (x_j - x_i)^T = F x_ij (-x_ij)^T
                for (int a = 0; a < D; ++a)
                    for (int b = 0; b < D; ++b)
                        M(a, b) -= FV*rij[a]*rij[b];
            },
            [&](label i, const matrix& M)
            {
                Eigen::FullPivLU<matrix> lu(M);
                out[i] = lu.isInvertible() ? matrix(lu.inverse())
                                           : matrix(matrix::Identity());
            }
        );
        return out;
    }

    //- Renormalised gradient L_i sum_j (f_j - f_i) grad_i W_ij V_j
    std::vector<vec> renormalisedGradient
    (
        const std::vector<double>& f,
        const std::vector<matrix>& L
    ) const
    {
        std::vector<vec> g = gradient(f);
        for (label i = 0; i < ps_.nOwned; ++i)
        {
            Eigen::Matrix<double, D, 1> gi;
            for (int d = 0; d < D; ++d) gi(d) = g[i][d];
            gi = L[i]*gi;
            for (int d = 0; d < D; ++d) g[i][d] = gi(d);
        }
        return g;
    }

    std::vector<vec> renormalisedGradient(const std::vector<double>& f) const
    {
        return renormalisedGradient(f, renormalisation());
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif
