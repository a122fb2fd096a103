#include "sphSystemD.H"
#include "kernelDispatch.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<int D>
template<class K, Foam::SPH::viscosityKind VK, Foam::SPH::diffusionKind DK>
void Foam::SPH::sphSystemD<D>::rateLoop(const K& kern)
{
    const label n = ps_.nOwned;
    const vec* __restrict__ x = ps_.x.data();
    const vec* __restrict__ U = ps_.U.data();
    const vec* __restrict__ Uw = ps_.Uw.data();
    const double* __restrict__ rho = ps_.rho.data();
    const double* __restrict__ p = ps_.p.data();
    const double* __restrict__ m = ps_.m.data();
    const std::uint8_t* __restrict__ type = ps_.type.data();
    const vec* gradRho =
        DK == diffusionKind::antuono ? ps_.extraVector("gradRho").data() : nullptr;
    vec* __restrict__ a = ps_.extraVector("dUdt").data();
    double* __restrict__ dr = ps_.extraScalar("dRhodt").data();

    const bool dbc = walls_->kind() == wallKind::dynamic;
    const vec g = g_;
    const double h = h_;
    const double c0 = eos_->c0();
    const double eta2 = 0.01*h*h;
    const double alphaHc0 = viscosity_->alpha()*h*c0;
    const double nu = viscosity_->nu();
    const double deltaHc0 = diffusion_->delta()*h*c0;

    #pragma omp parallel for schedule(dynamic, 128)
    for (label i = 0; i < n; ++i)
    {
        const bool fluid = (type[i] == fluidParticle);
        if (!fluid && !dbc)
        {
            a[i] = vec::zero();
            dr[i] = 0;
            continue;
        }

        const vec xi = x[i];
        const vec ui = U[i];
        const double rhoi = rho[i];
        const double pi = p[i];
        vec gi = vec::zero();
        if (DK == diffusionKind::antuono) gi = gradRho[i];

        vec accP = vec::zero();   // sum (p_i + p_j) F V_j x_ij
        vec accV = vec::zero();   // viscous acceleration
        double div = 0;           // sum (u_i - u_j).x_ij F V_j
        double diff = 0;          // sum psi_ij.grad W V_j

        cells_.forNeighbours
        (
            xi, ps_.x,
            [&](const label j, const vec& rij, const double r2)
            {
                if (j == i) return;
                const double F = kern.F(std::sqrt(r2));
                const double Vj = m[j]/rho[j];
                const double FV = F*Vj;

                const vec uij = ui - U[j];
                div += dot(uij, rij)*FV;
                accP += ((pi + p[j])*FV)*rij;

                if (VK == viscosityKind::artificial)
                {
                    const vec vij = ui - Uw[j];
                    const double vr = dot(vij, rij);
                    if (vr < 0)
                    {
                        // Pi_ij = -alpha h c0 vr/(r2 + eta2) / rho_ij
                        const double Pi =
                            -alphaHc0*vr/((r2 + eta2)*0.5*(rhoi + rho[j]));
                        accV -= (m[j]*Pi*F)*rij;
                    }
                }
                else if (VK == viscosityKind::laminar)
                {
                    const vec vij = ui - Uw[j];
                    // m_j (mu_i + mu_j)/(rho_i rho_j) F r2/(r2 + eta2) u_ij
                    const double c =
                        m[j]*nu*(rhoi + rho[j])/(rhoi*rho[j])*F*r2/(r2 + eta2);
                    accV += c*vij;
                }

                if (DK != diffusionKind::none)
                {
                    if (fluid && type[j] == fluidParticle)
                    {
                        double psi = -2.0*(rho[j] - rhoi);
                        if (DK == diffusionKind::antuono)
                        {
                            psi -= dot(gi + gradRho[j], rij);
                        }
                        diff += psi*FV;
                    }
                }
            }
        );

        dr[i] = rhoi*div + deltaHc0*diff;
        if (fluid)
        {
            a[i] = accV + g - (1.0/rhoi)*accP;
        }
        else
        {
            a[i] = vec::zero();
        }
    }
}


template<int D>
void Foam::SPH::sphSystemD<D>::computeRates()
{
    const viscosityKind vk = viscosity_->kind();
    const diffusionKind dk = diffusion_->kind();

    visitKernel<D>
    (
        kernel_(), h_,
        [&](const auto& K)
        {
            typedef std::decay_t<decltype(K)> KT;
            #define SPH_RATES_DK(VKV)                                         \
                switch (dk)                                                   \
                {                                                             \
                    case diffusionKind::none:                                 \
                        this->template rateLoop<KT, VKV, diffusionKind::none>(K); \
                        break;                                                \
                    case diffusionKind::molteniColagrossi:                    \
                        this->template rateLoop                               \
                            <KT, VKV, diffusionKind::molteniColagrossi>(K);   \
                        break;                                                \
                    case diffusionKind::antuono:                              \
                        this->template rateLoop<KT, VKV, diffusionKind::antuono>(K); \
                        break;                                                \
                }
            switch (vk)
            {
                case viscosityKind::none:
                    SPH_RATES_DK(viscosityKind::none); break;
                case viscosityKind::artificial:
                    SPH_RATES_DK(viscosityKind::artificial); break;
                case viscosityKind::laminar:
                    SPH_RATES_DK(viscosityKind::laminar); break;
            }
            #undef SPH_RATES_DK
        }
    );
}


// ************************************************************************* //
