/*---------------------------------------------------------------------------*\
Namespace
    Foam::SPH::dictionaryCheck

Description
    Checks of a dictionary that OpenFOAM's get/getOrDefault do not make:

      - allowOnly(dict, valid): every entry of dict is one of 'valid';
        anything else (a misspelled keyword, e.g. 'dxx' or 'densityDifusion')
        is a FatalIOError naming the entry and the file and listing the
        valid entries, instead of being ignored while a default is used;
      - finiteScalars(dict): every number of dict (and of its
        sub-dictionaries) is finite; OpenFOAM's reader traps the overflow of
        '1e999' as SIGFPE, so the file is pre-read with floating-point
        traps off and a non-finite number reported as a FatalIOError;
      - preRead(file): that pre-read of a whole dictionary file;
      - checkControlDict(case): the time controls of system/controlDict,
        before Time reads them.

SourceFiles
    dictionaryCheck.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_dictionaryCheck_H
#define SPH_dictionaryCheck_H

#include "dictionary.H"
#include "wordList.H"
#include "fileName.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace dictionaryCheck
{

//- FatalIOError for the first entry of dict that is not in valid
void allowOnly(const dictionary& dict, const wordList& valid);

//- FatalIOError for the first non-finite number in dict (recursive)
void finiteScalars(const dictionary& dict);

//- FatalIOError if entry 'name' of dict exists and is not a sub-dictionary
//  (a word where a block is expected, e.g. 'kernel wendlandC2;')
void mustBeDict(const dictionary& dict, const word& name);

//- Whether the word entry 'key' of dict (default: the usual choice) is the
//  alternative; any other word is a FatalIOError naming the entry and file
bool isAlternative
(
    const dictionary& dict,
    const word& key,
    const word& usual,
    const word& alternative
);

//- Read a dictionary file with floating-point traps off (an overflowing
//  number reads as inf instead of raising SIGFPE), then check that every
//  number is finite.  Returns false if the file does not exist.
bool preRead(const fileName& file, dictionary& dict);

//- The time controls of <casePath>/system/controlDict, checked before
//  OpenFOAM's Time reads them (it traps writeInterval 0 as SIGFPE, runs a
//  negative deltaT backward and loops forever on deltaT 0): deltaT,
//  writeInterval, maxDeltaT and maxCo positive, writeControl and startFrom
//  known words, endTime after startTime (startFrom startTime)
void checkControlDict(const fileName& casePath);

} // End namespace dictionaryCheck
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
