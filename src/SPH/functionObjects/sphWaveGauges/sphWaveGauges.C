// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "sphWaveGauges.H"
#include "addToRunTimeSelectionTable.H"
#include "IOmanip.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphWaveGauges, 0);
    addToRunTimeSelectionTable(functionObject, sphWaveGauges, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::sphWaveGauges::sphWaveGauges
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    sphFunctionObject(name, runTime, dict),
    direction_(0, 1, 0),
    sMin_(0),
    sMax_(0),
    spacing_(0),
    threshold_(0.5),
    nSamples_(0)
{
    read(dict);
    writeStart();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::sphWaveGauges::read(const dictionary& dict)
{
    sphFunctionObject::read(dict);

    const SPH::sphSystem& sys = sph();

    positions_ = dict.get<List<point>>("positions");
    if (positions_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'positions' is empty" << exit(FatalIOError);
    }

    const vector g(sys.gravity());
    vector d(mag(g) > 0 ? -g/mag(g) : vector(0, 1, 0));
    dict.readIfPresent("direction", d);
    if (sys.dim() == 2) d.z() = 0;
    if (!(mag(d) > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'direction' must be a non-zero vector"
            << (sys.dim() == 2 ? " in the x-y plane" : "")
            << exit(FatalIOError);
    }
    direction_ = d/mag(d);

    const Tuple2<scalar, scalar> range
    (
        dict.get<Tuple2<scalar, scalar>>("range")
    );
    sMin_ = range.first();
    sMax_ = range.second();
    if (!(sMax_ > sMin_))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'range' (sMin sMax) needs sMax > sMin, found "
            << range << exit(FatalIOError);
    }

    spacing_ = dict.getOrDefault<scalar>("spacing", 0.25*sys.dx());
    if (!(spacing_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'spacing' must be positive, found " << spacing_
            << exit(FatalIOError);
    }
    threshold_ = dict.getOrDefault<scalar>("threshold", 0.5);

    nSamples_ = label(std::ceil((sMax_ - sMin_)/spacing_ - 1e-9)) + 1;
    samples_.setSize(nSamples_*positions_.size());
    forAll(positions_, gi)
    {
        const point x0
        (
            planar(positions_[gi])
          - (planar(positions_[gi]) & direction_)*direction_
        );
        for (label k = 0; k < nSamples_; ++k)
        {
            const scalar s = min(sMin_ + k*spacing_, sMax_);
            samples_[gi*nSamples_ + k] = x0 + s*direction_;
        }
    }

    // Output file and its header
    if (writeToFile())
    {
        filePtr_ = createFile("elevation");
        OFstream& os = file();
        writeHeader(os, "Wave gauges: free-surface elevation (gamma < threshold)");
        writeHeaderValue(os, "direction", direction_);
        writeHeaderValue(os, "range", range);
        writeHeaderValue(os, "spacing", spacing_);
        writeHeaderValue(os, "threshold", threshold_);
        forAll(positions_, gi)
        {
            os  << "# Gauge " << gi << ' ' << positions_[gi] << nl;
        }
        writeCommented(os, "Time");
        forAll(positions_, gi)
        {
            writeTabbed(os, "gauge" + Foam::name(gi));
        }
        os  << endl;
    }

    return true;
}


Foam::scalar Foam::functionObjects::sphWaveGauges::elevation
(
    const UList<scalar>& gamma,
    const scalar s0,
    const scalar ds,
    const scalar sMax,
    const scalar threshold
)
{
    const label n = gamma.size();
    label k = 0;
    while (k < n && gamma[k] < threshold) ++k;     // dry bottom
    if (k == n) return s0;                        // dry gauge
    while (k < n && gamma[k] >= threshold) ++k;    // the water column
    if (k == n) return sMax;                      // wet to the top

    // gamma[k - 1] >= threshold > gamma[k]
    const scalar g0 = gamma[k - 1], g1 = gamma[k];
    const scalar f = (g0 - threshold)/max(g0 - g1, VSMALL);
    return min(s0 + (k - 1 + f)*ds, sMax);
}


bool Foam::functionObjects::sphWaveGauges::write()
{
    scalarField gamma, p, rho;
    vectorField U;
    sph().sampling().sampleFluid(samples_, gamma, p, rho, U);

    scalarField eta(positions_.size());
    forAll(positions_, gi)
    {
        eta[gi] = elevation
        (
            SubList<scalar>(gamma, nSamples_, gi*nSamples_),
            sMin_, spacing_, sMax_, threshold_
        );
    }

    if (writeToFile())
    {
        OFstream& os = file();
        writeCurrentTime(os);
        forAll(eta, gi) os << tab << eta[gi];
        os  << endl;
    }
    return true;
}


// ************************************************************************* //
