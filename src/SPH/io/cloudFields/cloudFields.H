/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::cloudFields

Description
    Every field of a cloud in a time directory, <time>/lagrangian/<cloud>/
    (the legacy positions and every labelField, scalarField and vectorField
    IOField there; Foam::SPH::cloudIO), held together so that a subset of
    the particles, or the particles of several clouds together, can be
    written as a cloud again: the decomposition of a case into processor
    directories and its reconstruction (sphDecompose, sphReconstruct).
    Reading checks that every field has one value per particle.

SourceFiles
    cloudFields.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_cloudFields_H
#define SPH_cloudFields_H

#include "Time.H"
#include "argList.H"
#include "HashTable.H"
#include "PtrList.H"
#include "vectorField.H"
#include "labelField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class cloudFields
{
    // Private Data

        vectorField positions_;
        HashTable<labelField> labels_;
        HashTable<scalarField> scalars_;
        HashTable<vectorField> vectors_;


public:

    // Constructors

        cloudFields() = default;

        //- Read the cloud of time 'instance' of runTime's case (a
        //  processor directory's with its own Time); FatalError naming the
        //  file if the positions are missing or a field has another size
        cloudFields
        (
            const Time& runTime,
            const word& instance,
            const word& cloudName
        );


    // Static Functions

        //- The name of the time of option -time among times, else the
        //  latest; empty if there is none
        static word selectTime(const instantList& times, const argList& args);

        //- The Times of the case's processor directories processor0 ...
        //  processor<N-1>; FatalError if there is none or one is missing
        static void processorTimes(const argList& args, PtrList<Time>& times);

        //- The clouds of time timeName of the processor directories
        //  together, in the order of the particles' ids; FatalError
        //  naming the directory for a missing or damaged cloud, and for an
        //  id in two particles
        static cloudFields gather
        (
            const PtrList<Time>& procTimes,
            const word& timeName,
            const word& cloudName
        );


    // Member Functions

        label size() const { return positions_.size(); }
        const vectorField& positions() const { return positions_; }

        //- The field names, sorted (positions not included)
        wordList names() const;

        //- The label field 'name' (FatalError if there is none)
        const labelField& labels(const word& name) const;

        const HashTable<labelField>& labelFields() const { return labels_; }
        const HashTable<scalarField>& scalarFields() const { return scalars_; }
        const HashTable<vectorField>& vectorFields() const { return vectors_; }

        //- The particles of the list, in its order
        cloudFields subset(const labelUList& particles) const;

        //- Append the particles of c, which has the same fields (else a
        //  FatalError naming 'where' and the field)
        void append(const cloudFields& c, const string& where);

        //- Write every field into the directory 'instance' (relative to
        //  the case) for time timeName, in the run's write format
        void write
        (
            const Time& runTime,
            const fileName& instance,
            const word& timeName,
            const word& cloudName
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
