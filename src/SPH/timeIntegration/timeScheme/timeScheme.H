/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::timeScheme

Description
    Time integration of positions, velocities and densities.

Usage
    Dictionary \c timeScheme of constant/sphProperties:
    \verbatim
    timeScheme { type kickDriftKick; }
    \endverbatim
    \table
        Property | Description                              | Required | Default
        type     | kickDriftKick or predictorCorrector      | yes      |
    \endtable

SourceFiles
    timeScheme.C
    timeSchemeNew.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_timeScheme_H
#define SPH_timeScheme_H

#include "dictionary.H"
#include "wordList.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "particleSet.H"
#include <functional>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class timeScheme
{
protected:

    //- The model's dictionary (kept for error messages)
    const dictionary& dict_;



public:

    //- Runtime type information
    TypeName("timeScheme");

    declareRunTimeSelectionTable
    (
        autoPtr,
        timeScheme,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        explicit timeScheme(const dictionary& dict);

        //- Select from the 'type' entry of dict; an unknown name is a
        //  FatalIOError listing the valid names
        static autoPtr<timeScheme> New(const dictionary& dict);


    virtual ~timeScheme() = default;


    // Member Functions

        //- Identity for the compile-time dispatch
        //- Advance the particles by dt: positions, velocities and densities
        //  of the fluid (and the densities of the walls when wallDensity),
        //  calling evaluate(f) for the rates (dUdt, dRhodt) where the scheme
        //  needs them, f the fraction of the step at which the particles
        //  then are (0 start, 1 end: moving walls are placed at t + f dt);
        //  the rates of the start of the step are those of the last
        //  evaluation
        virtual void step
        (
            particleSet<2>& ps,
            const std::function<void(scalar)>& evaluate,
            const scalar dt,
            const bool wallDensity
        ) const = 0;

        virtual void step
        (
            particleSet<3>& ps,
            const std::function<void(scalar)>& evaluate,
            const scalar dt,
            const bool wallDensity
        ) const = 0;

        //- The rates of the last step are part of the state (written, and
        //  read back for an exact restart)
        virtual bool ratesInState() const { return false; }

        //- The entries its dictionary may hold: any other is refused by
        //  New() (a misspelled keyword must not leave a default in use)
        virtual wordList entries() const;

        const dictionary& dict() const { return dict_; }


        //- Rate evaluations per step
        virtual label nEvaluations() const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- The step() of both dimensions for a Scheme with a static template
//  advance<D>(ps, evaluate, dt, wallDensity) (explicitly instantiated in
//  the scheme's .C file, after advance)
template<class Scheme>
class timeSchemeOf
:
    public timeScheme
{
public:

    explicit timeSchemeOf(const dictionary& dict)
    :
        timeScheme(dict)
    {}

    virtual void step
    (
        particleSet<2>& ps,
        const std::function<void(scalar)>& evaluate,
        const scalar dt,
        const bool wallDensity
    ) const
    {
        Scheme::template advance<2>(ps, evaluate, dt, wallDensity);
    }

    virtual void step
    (
        particleSet<3>& ps,
        const std::function<void(scalar)>& evaluate,
        const scalar dt,
        const bool wallDensity
    ) const
    {
        Scheme::template advance<3>(ps, evaluate, dt, wallDensity);
    }
};


} // End namespace SPH
} // End namespace Foam

#endif
