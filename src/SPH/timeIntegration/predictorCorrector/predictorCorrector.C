// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "predictorCorrector.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace timeSchemes
{
    defineTypeNameAndDebug(predictorCorrector, 0);
    addToRunTimeSelectionTable(timeScheme, predictorCorrector, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::timeSchemes::predictorCorrector::predictorCorrector(const dictionary& dict)
:
    timeSchemeOf<predictorCorrector>(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<int D>
void Foam::SPH::timeSchemes::predictorCorrector::advance
(
    particleSet<D>& ps,
    const std::function<void(scalar)>& evaluate,
    const scalar dt,
    const bool wallDensity
)
{
    typedef Vec<D> vec;

    const double hdt = 0.5*dt;

    evaluate(0);

    std::vector<vec>& a = ps.vectorField("dUdt");
    std::vector<double>& dr = ps.scalarField("dRhodt");
    std::vector<vec>& U0 = ps.addVector("Uhalf");
    std::vector<vec>& x0 = ps.addVector("x0");
    std::vector<double>& r0 = ps.addScalar("rhoHalf");

    // Predictor: half a step with the rates of the start
    label n = ps.nOwned;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (ps.type[i] == fluidParticle)
        {
            U0[i] = ps.U[i];
            x0[i] = ps.x[i];
            r0[i] = ps.rho[i];
            ps.x[i] += hdt*ps.U[i];
            ps.U[i] += hdt*a[i];
            ps.rho[i] += hdt*dr[i];
        }
        else if (wallDensity)
        {
            r0[i] = ps.rho[i];
            ps.rho[i] += hdt*dr[i];
        }
    }

    evaluate(0.5);

    // Corrector: the full step with the rates of the half step
    n = ps.nOwned;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (ps.type[i] == fluidParticle)
        {
            const vec Un = U0[i] + dt*a[i];
            ps.x[i] = x0[i] + hdt*(U0[i] + Un);
            ps.U[i] = Un;
            ps.rho[i] = r0[i] + dt*dr[i];
        }
        else if (wallDensity)
        {
            ps.rho[i] = r0[i] + dt*dr[i];
        }
    }
}


// * * * * * * * * * * * * * * Explicit Instantiation  * * * * * * * * * * //

template class Foam::SPH::timeSchemeOf<Foam::SPH::timeSchemes::predictorCorrector>;

