// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "kickDriftKick.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace timeSchemes
{
    defineTypeNameAndDebug(kickDriftKick, 0);
    addToRunTimeSelectionTable(timeScheme, kickDriftKick, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::timeSchemes::kickDriftKick::kickDriftKick(const dictionary& dict)
:
    timeSchemeOf<kickDriftKick>(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<int D>
void Foam::SPH::timeSchemes::kickDriftKick::advance
(
    particleSet<D>& ps,
    const std::function<void(scalar)>& evaluate,
    const scalar dt,
    const bool wallDensity
)
{
    typedef Vec<D> vec;

    std::vector<vec>& a = ps.vectorField("dUdt");
    std::vector<double>& dr = ps.scalarField("dRhodt");
    std::vector<vec>& Uh = ps.addVector("Uhalf");
    std::vector<double>& rh = ps.addScalar("rhoHalf");
    const double hdt = 0.5*dt;

    // Kick with the rates of the last evaluation, drift, and the predicted
    // end values (the particles' state if the evaluation below fails)
    // (each thread the particles of its range in the pair loops)
    label n = ps.nOwned;
    #pragma omp parallel
    {
        label b, e;
        ps.ranges.range(n, b, e);
        for (label i = b; i < e; ++i)
        {
            if (ps.type[i] == fluidParticle)
            {
                Uh[i] = ps.U[i] + hdt*a[i];
                rh[i] = ps.rho[i] + hdt*dr[i];
                ps.x[i] += dt*Uh[i];
                ps.U[i] = Uh[i] + hdt*a[i];
                ps.rho[i] = rh[i] + hdt*dr[i];
            }
            else if (wallDensity)
            {
                rh[i] = ps.rho[i] + hdt*dr[i];
                ps.rho[i] = rh[i] + hdt*dr[i];
            }
        }
    }

    evaluate(1);

    // Closing kick with the new rates (the evaluation may have reordered
    // the particles: the fields moved with them)
    n = ps.nOwned;
    #pragma omp parallel
    {
        label b, e;
        ps.ranges.range(n, b, e);
        for (label i = b; i < e; ++i)
        {
            if (ps.type[i] == fluidParticle)
            {
                ps.U[i] = Uh[i] + hdt*a[i];
                ps.rho[i] = rh[i] + hdt*dr[i];
            }
            else if (wallDensity)
            {
                ps.rho[i] = rh[i] + hdt*dr[i];
            }
        }
    }
}


// * * * * * * * * * * * * * * Explicit Instantiation  * * * * * * * * * * //

template class Foam::SPH::timeSchemeOf<Foam::SPH::timeSchemes::kickDriftKick>;

