/*---------------------------------------------------------------------------*\
Namespace
    Foam::SPH::setupChecks

Description
    Checks of the dictionaries of the set-up utilities (sphSetParticles,
    sphPacking) so that no bad input is silently replaced by a default or
    ends in a crash: every failure is a FatalIOError naming the entry and
    the file.

      - checkEntries: an entry that is not one of the valid keywords (a
        misspelled 'dxx', a typo inside a region) is refused, listing the
        valid entries;
      - subDict / optionalSubDict: a word or a value where a sub-dictionary
        is expected (e.g. 'kernel wendlandC2;') is refused instead of
        OpenFOAM's abort (subDict) or its warning and empty dictionary
        (subOrEmptyDict);
      - allSubDicts: every entry of a dictionary of regions or shapes must
        be a sub-dictionary (a region given as a word is refused, not
        skipped);
      - spacing: dx must be finite and positive and dx^D representable;
      - checkParticleCount: the particle (or lattice point) count estimated
        from the volumes before anything is allocated must not exceed
        maxParticles;
      - fpeTrapPause: OpenFOAM traps floating-point overflow (FOAM_SIGFPE),
        and its number reader (strtod) overflows on a literal such as
        1e999: the dictionaries are read with the trap paused, so that such
        a literal becomes a bad token and a FatalIOError naming the entry,
        not a SIGFPE inside the reader.

Usage
    \verbatim
    SPH::setupChecks::fpeTrapPause pause;   // while reading dictionaries
    ...
    SPH::setupChecks::checkEntries(dict, {"origin", "regions"});
    const dictionary& rd = SPH::setupChecks::subDict(dict, "regions");
    const scalar dx = SPH::setupChecks::spacing(sphProperties, dim);
    \endverbatim

SourceFiles
    setupChecks.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_setupChecks_H
#define SPH_setupChecks_H

#include "dictionary.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace setupChecks
{

//- Default of the optional entry maxParticles of the set-up dictionaries
constexpr double defaultMaxParticles = 5e7;


//- Pause OpenFOAM's floating-point exception trapping (restored on
//  destruction, with the flags raised meanwhile cleared)
class fpeTrapPause
{
    int saved_;

public:

    fpeTrapPause();
    ~fpeTrapPause();

    fpeTrapPause(const fpeTrapPause&) = delete;
    void operator=(const fpeTrapPause&) = delete;
};


//- FatalIOError for an entry of dict whose keyword is not in valid; what
//  describes the dictionary (e.g. "region column")
void checkEntries
(
    const dictionary& dict,
    const wordList& valid,
    const string& what = ""
);

//- The sub-dictionary key of dict: FatalIOError when it is missing or is
//  not a dictionary
const dictionary& subDict(const dictionary& dict, const word& key);

//- The optional sub-dictionary key of dict: nullptr when absent,
//  FatalIOError when it is there but not a dictionary
const dictionary* optionalSubDict(const dictionary& dict, const word& key);

//- Every entry of dict must be a sub-dictionary (what: "region", "shape")
void allSubDicts(const dictionary& dict, const string& what);

//- The particle spacing dx (entry 'dx' of dict): finite, positive, with
//  dx^dim representable; FatalIOError otherwise
scalar spacing(const dictionary& dict, const label dim);

//- The optional entry maxParticles of setupDict (default 5e7): positive
double maxParticles(const dictionary& setupDict);

//- FatalIOError (in dxDict, naming 'dx') when count > maxParticles of
//  setupDict; what says what was counted (e.g. "particles")
void checkParticleCount
(
    const dictionary& dxDict,
    const scalar dx,
    const double count,
    const dictionary& setupDict,
    const string& what
);


} // End namespace setupChecks
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
