/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::particleStateIO

Description
    The particles of a time directory, read and written:
    <time>/lagrangian/<cloudName>/ (positions, type, rho, U, mass, origId,
    and the rates dUdt and dRhodt of a time scheme that keeps them in its
    state, for an exact restart), through cloudIO.  Reading checks what a
    field cannot check alone: a 2D case's particles in one z plane, a 3D
    case's not; a time directory written by sphFoam (it has uniform/time)
    must hold every field it wrote.  Writing goes to a temporary directory
    committed at the end (never half-written; a failed write removes it and
    names the cause).  The table of the fields: Foam::SPH::sphSettings.

SourceFiles
    particleStateIO.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_particleStateIO_H
#define SPH_particleStateIO_H

#include "particleSet.H"
#include "sphSettings.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D>
class particleStateIO
{
    // Private Data

        const Time& runTime_;
        const sphSettings& settings_;

        //- constant/sphProperties (named in errors)
        const IOdictionary& dict_;

        particleSet<D>& ps_;
        const scalar dx_;

        //- The z of a 2D case's particles
        scalar zPlane_;

        //- The rates of the last step were read
        bool ratesRead_;


    // Private Member Functions

        //- Positions, and the dimension against their z extent
        void readPositions();

        //- type, rho (required), mass, U, origId, rates
        void readFields();

public:

    //- Reads into and writes from ps
    particleStateIO
    (
        const Time& runTime,
        const sphSettings& settings,
        const IOdictionary& dict,
        particleSet<D>& ps
    );


    // Member Functions

        //- Read the particles of the current time
        void read();

        //- The z of a 2D case's particles (after read)
        scalar zPlane() const { return zPlane_; }

        //- The rates of the last step were read (after read)
        bool ratesRead() const { return ratesRead_; }

        //- On a blow-up: the state before the step (backup, at backupTime,
        //  time index backupIndex) is the last good one.  It is written to
        //  its own time directory unless that is the start time (whose
        //  files are the run's input and stay untouched) or this run wrote
        //  it already at a write time; returns where it is
        string keepLastGood
        (
            particleSet<D>& backup,
            const scalar zPlane,
            const scalar backupTime,
            const label backupIndex,
            const scalar dt,
            const word& startTimeName,
            const label lastWriteIndex,
            const dictionary& bodies = dictionary::null,
            const dictionary& openBoundaries = dictionary::null
        ) const;

        //- Write ps (owned entries) as time timeName (atomic), with the
        //  floating bodies' states (uniform/sphBodies) when bodies holds
        //  any, and the open boundaries' (uniform/sphOpenBoundaries)
        void write
        (
            const particleSet<D>& ps,
            const scalar zPlane,
            const scalar t,
            const word& timeName,
            const label timeIndex,
            const scalar dt,
            const dictionary& bodies = dictionary::null,
            const dictionary& openBoundaries = dictionary::null
        ) const;
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
