/*---------------------------------------------------------------------------*\
Description
    Helpers of the pair-term unit tests: a lattice block with the
    evaluationState the solver's rate loop reads (fields V = m/rho, dUdt,
    dRhodt registered as ratePassesI.H expects), the models of a case built
    from a dictionary with their run-time selectors (as the solver builds
    them), and two ways of running the terms:
      - passes(models): the solver's own evaluatePasses (the pre-passes and
        the rate loop with the term list the dispatch of ratePassesI.H
        assembles from the models and options), explicitly instantiated in
        libSPH;
      - withKernel(fn, single): fn(K) with the kernel as the loops see it
        (single: the pair arithmetic in single precision), to run
        detail::rateLoop (the solver's fusedLoop call) over a given term
        list, for sums only the accumulators hold (renormalisationTerm's
        nearSurface()).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef pairTermTestHelpers_H
#define pairTermTestHelpers_H

#include "sphTestHelpers.H"
#include "ratePassesI.H"
#include "equationOfState.H"
#include "IStringStream.H"

#include <random>
#include <string>

// The passes are instantiated in libSPH (ratePasses_<D>D.C): not again here
// (ratePassesI.H is included for detail::rateLoop)
namespace Foam
{
namespace SPH
{
    extern template void evaluatePasses<2>
    (
        const gatheredKernel<2>&, const schemeModels&,
        const evaluationState<2>&, cellList<2>&, const bool
    );
    extern template void evaluatePasses<3>
    (
        const gatheredKernel<3>&, const schemeModels&,
        const evaluationState<3>&, cellList<3>&, const bool
    );
}
}


namespace sphTest
{

using namespace Foam;
using namespace Foam::SPH;


//- The entries of the model sub-dictionaries of a case (the fluid
//  dictionary of constant/sphProperties); defaults: every model off
struct modelEntries
{
    std::string eos = "type linear; c0 20;";
    std::string viscosity = "type none;";
    std::string diffusion = "type none;";
    std::string walls = "type dynamic;";
    std::string shifting = "type none;";
    bool kgcContinuity = false;
    bool kgcMomentum = false;
    bool tic = false;
    //- densityEquation summation (schemeModels::summationDensity)
    bool summationDensity = false;
    //- pressureGradient difference (schemeModels::pressureDifference)
    bool pressureDifference = false;
};


//- The models of a case, selected by their New() from the dictionary (they
//  keep references into it: not copyable)
class caseModels
{
    dictionary dict_;

public:

    autoPtr<equationOfState> eos;
    autoPtr<viscosityModel> viscosity;
    autoPtr<densityDiffusion> diffusion;
    autoPtr<wallBoundary> walls;
    autoPtr<particleShifting> shifting;
    const modelEntries entries;

    explicit caseModels(const modelEntries& e = modelEntries(), const double rho0 = 1000)
    :
        entries(e)
    {
        IStringStream is
        (
            "rho0 " + std::to_string(rho0) + ";"
            " equationOfState { " + e.eos + " }"
            " viscosity { " + e.viscosity + " }"
            " densityDiffusion { " + e.diffusion + " }"
            " walls { " + e.walls + " }"
            " shifting { " + e.shifting + " }"
        );
        dict_.read(is);
        eos = equationOfState::New(dict_.subDict("equationOfState"));
        viscosity = viscosityModel::New(dict_.subDict("viscosity"));
        diffusion = densityDiffusion::New(dict_.subDict("densityDiffusion"));
        walls = wallBoundary::New(dict_.subDict("walls"));
        shifting = particleShifting::New(dict_.subDict("shifting"));
    }

    caseModels(const caseModels&) = delete;
    void operator=(const caseModels&) = delete;

    //- The models and options as the passes see them
    schemeModels scheme() const
    {
        return schemeModels
        {
            eos(), viscosity(), diffusion(), walls(), shifting(),
            entries.kgcContinuity, entries.kgcMomentum, entries.tic,
            entries.summationDensity, entries.pressureDifference
        };
    }
};


//- A point near the block's centre, off the lattice's symmetry planes
template<int D>
Vec<D> centre(const latticeBlock<D>& L)
{
    Vec<D> c;
    for (int d = 0; d < D; ++d) c[d] = 0.5*L.length(d) + 0.0013*(d + 1);
    return c;
}


//- u = omega x (x - c) (2D: omega along z)
template<int D>
Vec<D> rotation(const Vec<D>& r);

template<>
inline Vec<2> rotation<2>(const Vec<2>& r)
{
    const double w = 2.3;
    Vec<2> u;
    u[0] = -w*r[1];
    u[1] = w*r[0];
    return u;
}

template<>
inline Vec<3> rotation<3>(const Vec<3>& r)
{
    const double w[3] = {0.8, -1.4, 1.9};
    Vec<3> u;
    u[0] = w[1]*r[2] - w[2]*r[1];
    u[1] = w[2]*r[0] - w[0]*r[2];
    u[2] = w[0]*r[1] - w[1]*r[0];
    return u;
}


//- A lattice block (sphTestHelpers.H) with its evaluationState: h, dx, c0,
//  rho0 and gravity g (zero unless set)
template<int D>
struct termLattice
:
    public latticeBlock<D>
{
    typedef Vec<D> vec;

    double c0;
    double rho0;
    vec g;

    termLattice
    (
        const std::string& kernelName,
        const double hdx,
        const std::array<int, D>& nn,
        const double spacing,
        const std::array<bool, D>& per = std::array<bool, D>{},
        const double rho0_ = 1000.0,
        const double c0_ = 20.0
    )
    :
        latticeBlock<D>(kernelName, hdx, nn, spacing, per, rho0_),
        c0(c0_),
        rho0(rho0_),
        g(vec::zero())
    {
        this->ps.addScalar("V");
        this->ps.addVector("dUdt");
        this->ps.addScalar("dRhodt");
    }

    //- The state of one evaluation
    evaluationState<D> state()
    {
        return evaluationState<D>
        {
            this->ps, this->h, this->dx, c0, rho0, g, false
        };
    }

    //- After the owned fields are set: Uw = U of the fluid particles and
    //  V = m/rho (as sphSystemD::updateState), halos refreshed
    void update()
    {
        particleSet<D>& ps = this->ps;
        std::vector<double>& V = ps.scalarField("V");
        for (label i = 0; i < ps.nOwned; ++i)
        {
            if (ps.type[i] == fluidParticle) ps.Uw[i] = ps.U[i];
            V[i] = ps.m[i]/ps.rho[i];
        }
        if (ps.size() > ps.nOwned) ps.updateHalos();
    }

    //- Move every owned particle by a random offset of up to amp dx along
    //  each direction (non-periodic blocks only) and rebuild the cell list
    void jitter(const double amp, const unsigned seed = 7)
    {
        std::mt19937 gen(seed);
        std::uniform_real_distribution<double> u(-amp, amp);
        for (label i = 0; i < this->ps.nOwned; ++i)
        {
            for (int d = 0; d < D; ++d) this->ps.x[i][d] += u(gen)*this->dx;
        }
        this->cells.build(this->ps.x, this->ps.size(), this->R);
    }

    //- fn(K) with the block's kernel as the pair loops see it
    template<class Fn>
    void withKernel(Fn&& fn, const bool single = false) const
    {
        fn(gatheredKernel<D>(this->kern(), this->h, single));
    }

    //- The solver's passes (pre-passes and, with rates, the rate loop) for
    //  the models; update() first
    void passes(const caseModels& models, const bool rates = true)
    {
        update();
        const evaluationState<D> s(state());
        const schemeModels sm(models.scheme());
        withKernel
        (
            [&](const auto& K)
            {
                evaluatePasses<D>(K, sm, s, this->cells, rates);
            }
        );
    }

    const std::vector<vec>& dUdt() { return this->ps.vectorField("dUdt"); }
    const std::vector<double>& dRhodt() { return this->ps.scalarField("dRhodt"); }

    //- Distance of owned particle i below the top face (y)
    double depth(const label i) const
    {
        return this->length(1) - this->ps.x[i][1];
    }
};


//- A term after renormalisationTerm in the list that copies what only its
//  accumulator holds: nearSurface(), the smallest eigenvalue of M and
//  whether L was formed
template<int D>
struct renormalisationProbe
{
    static constexpr bool needsW = false;
    struct accumulator {};

    int* nearSurface;
    double* lambda;
    int* corrected;

    inline void begin(const label, accumulator&) const {}
    inline void pair(accumulator&, const pairGeometry<D>&) const {}

    template<class Sums>
    inline void finish
    (
        const label i,
        accumulator&,
        const Sums& sums,
        particleRates<D>&
    ) const
    {
        static_assert(Sums::template has<renormalisationTerm<D>>(), "");
        const auto* R = sums.template find<renormalisationTerm<D>>();
        nearSurface[i] = R->nearSurface();
        lambda[i] = minEigenvalue<D>(R->M);
        corrected[i] = R->corrected;
    }
};


//- Owned particle at position x (to 1e-6 dx), -1 if none
template<int D>
label findParticle(const particleSet<D>& ps, const Vec<D>& x, const double dx)
{
    for (label j = 0; j < ps.nOwned; ++j)
    {
        if (magSqr(ps.x[j] - x) < 1e-12*dx*dx) return j;
    }
    return -1;
}


//- Slab: periodic along every direction but y (d = 1), free faces at y = 0
//  and y = n[1] dx
template<int D>
std::array<bool, D> slabPeriodic()
{
    std::array<bool, D> p;
    for (int d = 0; d < D; ++d) p[d] = (d != 1);
    return p;
}

} // End namespace sphTest

#endif

// ************************************************************************* //
