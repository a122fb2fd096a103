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

\*---------------------------------------------------------------------------*/

#ifndef SPH_timeScheme_H
#define SPH_timeScheme_H

#include "dictionary.H"
#include "wordList.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- Identities used for the compile-time dispatch of the pair loops
enum class timeSchemeKind
{
    kickDriftKick,
    predictorCorrector
};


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
        virtual timeSchemeKind kind() const = 0;

        //- The entries its dictionary may hold: any other is refused by
        //  New() (a misspelled keyword must not leave a default in use)
        virtual wordList entries() const;

        const dictionary& dict() const { return dict_; }


        //- Rate evaluations per step
        virtual label nEvaluations() const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif
