/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::wallBoundary

Description
    Solid wall model for the fixed wall particles (several layers covering the
    kernel support).

Usage
    Dictionary \c walls of constant/sphProperties:
    \verbatim
    walls { type adami; slip noSlip; }
    \endverbatim
    \table
        Property | Description                           | Required | Default
        type     | adami or dynamic                      | no       | adami
        slip     | noSlip or freeSlip (adami)            | no       | noSlip
        noTension | wall pressure >= background (adami)  | no       | no
    \endtable

SourceFiles
    wallBoundary.C
    wallBoundaryNew.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_wallBoundary_H
#define SPH_wallBoundary_H

#include "dictionary.H"
#include "wordList.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class wallBoundary
{
protected:

    //- The model's dictionary (kept for error messages)
    const dictionary& dict_;

public:

    //- Runtime type information
    TypeName("wallBoundary");

    declareRunTimeSelectionTable
    (
        autoPtr,
        wallBoundary,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        explicit wallBoundary(const dictionary& dict);

        //- Select from the 'type' entry of dict; an unknown name is a
        //  FatalIOError listing the valid names
        static autoPtr<wallBoundary> New(const dictionary& dict);


    virtual ~wallBoundary() = default;


    // Member Functions

        //- Identity for the compile-time dispatch
        //- Wall particles evolve their density by the continuity equation
        //  (the rate loop computes them too)
        virtual bool evolvesDensity() const { return false; }

        //- A model with a pre-pass before the rate loop sets this and has
        //  member template prePassTerm<D>
        static constexpr bool hasPrePass = false;

        //- A model with a guard after the step sets this and has a member
        //  template guard<D, Kernel>
        static constexpr bool hasGuard = false;

        //- Fluid particles put back onto the wall surface so far
        virtual label guardCorrections() const { return 0; }

        //- The entries its dictionary may hold: any other is refused by
        //  New() (a misspelled keyword must not leave a default in use)
        virtual wordList entries() const;

        const dictionary& dict() const { return dict_; }


        //- No-slip viscous condition?

        //- Wall pressure clipped at the background pressure
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif
