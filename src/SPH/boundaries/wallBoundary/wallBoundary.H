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

//- Identities used for the compile-time dispatch of the pair loops
enum class wallKind
{
    adami,
    dynamic
};


class wallBoundary
{
protected:

    //- The model's dictionary (kept for error messages)
    const dictionary& dict_;

    //- No-slip (true) or free-slip (false) viscous condition
    bool noSlip_;

    //- The wall pressure is not below the background pressure (a wall
    //  pushes the fluid but does not pull it: adami 'noTension')
    bool noTension_;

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
        virtual wallKind kind() const = 0;

        //- The entries its dictionary may hold: any other is refused by
        //  New() (a misspelled keyword must not leave a default in use)
        virtual wordList entries() const;

        const dictionary& dict() const { return dict_; }


        //- No-slip viscous condition?
        bool noSlip() const { return noSlip_; }

        //- Wall pressure clipped at the background pressure
        bool noTension() const { return noTension_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif
