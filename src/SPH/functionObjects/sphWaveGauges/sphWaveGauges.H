/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::sphWaveGauges

Group
    grpSPHFunctionObjects

Description
    Free-surface elevation along gauge lines.  Gauge i is the line

        x(s) = x_i - (x_i . d) d + s d,    s in [sMin, sMax]

    (x_i: the 'positions', d: the unit 'direction'; the component of x_i
    along d is ignored).  The kernel sum of the fluid particles

        gamma(x) = sum_j W(x - x_j) V_j     (1 in the fluid, ~1/2 on a
                                             free surface, 0 in the air)

    is sampled at s = sMin, sMin + ds, ... up to sMax (ds = 'spacing',
    default dx/4); going up from sMin, the elevation is the first s where
    gamma drops below 'threshold' (default 0.5) after the first sample at
    or above it, interpolated linearly between the two samples.  A dry
    gauge (gamma below the threshold everywhere) reads sMin, one wet up to
    the top reads sMax.  Droplets above the surface are not seen: the scan
    stops at the first crossing.

    Output: postProcessing/\<name\>/\<startTime\>/elevation.dat, one column
    per gauge (the coordinate s of the surface, e.g. the height y when
    d = (0 1 0)), '# Gauge i (x y z)' header lines.

Usage
    system/controlDict:
    \verbatim
    functions
    {
        waveGauges
        {
            type            sphWaveGauges;
            libs            (SPH);
            positions       ((0.2286 0 0) (0.1 0 0));   // x (and z in 3D)
            direction       (0 1 0);        // default: against g
            range           (0 0.2);        // sMin sMax along direction [m]
            spacing         0.0005;         // default dx/4 [m]
            writeControl    runTime;
            writeInterval   0.001;
        }
    }
    \endverbatim

    \table
        Property     | Description                         | Required | Default
        type         | sphWaveGauges                       | yes |
        libs         | (SPH)                               | yes |
        positions    | one point per gauge line [m]        | yes |
        direction    | along the lines (normalised)        | no  | -g/abs(g)
        range        | (sMin sMax), coordinate along direction [m] | yes |
        spacing      | sample spacing along the line [m]   | no  | dx/4
        threshold    | gamma of the surface                | no  | 0.5
        writeAtStart | a row at the start time             | no  | yes
    \endtable

See also
    Foam::functionObjects::sphFunctionObject

SourceFiles
    sphWaveGauges.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphWaveGauges_H
#define functionObjects_sphWaveGauges_H

#include "sphFunctionObject.H"
#include "Tuple2.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class sphWaveGauges
:
    public sphFunctionObject
{
    // Private Data

        List<point> positions_;
        vector direction_;
        scalar sMin_;
        scalar sMax_;
        scalar spacing_;
        scalar threshold_;

        //- Samples per gauge and the sample points (gauge-major)
        label nSamples_;
        List<point> samples_;


public:

    //- Runtime type information
    TypeName("sphWaveGauges");

    sphWaveGauges
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual ~sphWaveGauges() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        //- Free-surface elevation of every gauge, from a gamma profile
        //  sampled at s0, s0 + ds, ... (public for tests)
        static scalar elevation
        (
            const UList<scalar>& gamma,
            const scalar s0,
            const scalar ds,
            const scalar sMax,
            const scalar threshold
        );

        virtual bool write();
};


} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
