/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::dampingZones

Description
    Absorbing zones at the end of a flume or tank: after every step the
    velocity of a fluid particle in a zone is relaxed,
        U <- U exp(-beta s^2 dt),   s = clamp((x - x_start).e / L, 0, 1)
    e = (x_end - x_start)/L, L = |x_end - x_start|: nothing at x_start,
    beta at x_end and beyond, growing quadratically between, so that an
    incoming wave meets no sudden change of impedance and is absorbed over
    the zone instead of reflected (the quadratic velocity relaxation of
    Altomare et al., Coastal Eng. 127 (2017) 37-54, in exponential form so
    that beta dt > 1 cannot reverse a velocity).  A zone a wavelength or
    more long with beta of a few wave frequencies absorbs most of a wave;
    the tutorial wavemakerFlume measures its reflection.
    A zone may be limited to a box (min, max) across the flume.

Usage
    \verbatim
    dampingZones
    {
        beach
        {
            start       (6 0 0);    // damping starts [m]
            end         (9 0 0);    // full strength from here on [m]
            beta        10;         // [1/s]
        }
    }
    \endverbatim
    \table
        Property | Description                                  | Required | Default
        start    | point where the damping starts               | yes |
        end      | point of full damping (direction start-end)  | yes |
        beta     | relaxation rate at full damping [1/s]        | yes |
        min      | lower corner of a box limiting the zone      | no  | none
        max      | upper corner of that box                     | no  | none
    \endtable

SourceFiles
    dampingZones.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_dampingZones_H
#define SPH_dampingZones_H

#include "dictionary.H"
#include "DynamicList.H"
#include "point.H"
#include "wordList.H"
#include "particleSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class dampingZones
{
public:

    struct zone
    {
        point start;
        vector e;
        scalar L;
        scalar beta;
        bool limited;
        point lo, hi;
    };


private:

    // Private Data

        DynamicList<zone> zones_;
        wordList names_;


public:

    // Constructors

        //- Read the dampingZones dictionary of sphDict (none: inactive)
        dampingZones(const dictionary& sphDict, const label dim);


    // Member Functions

        bool active() const { return zones_.size() > 0; }

        const wordList& names() const { return names_; }

        //- The relaxation factor exp(-beta s^2 dt) of the point p (1 outside
        //  every zone; the product over overlapping zones)
        scalar factor(const point& p, const scalar dt) const;

        //- Relax the velocities of the owned fluid particles over dt
        template<int D>
        void apply(particleSet<D>& ps, const scalar dt) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
