// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "dictionaryCheck.H"
#include "setupChecks.H"
#include "IFstream.H"
#include "error.H"
#include "FlatOutput.H"
#include <cfenv>
#include <cerrno>
#include <cstring>
#include <cctype>
#include <fstream>
#include <sstream>
#include <cmath>

// * * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

namespace
{

//- A number of the file beyond double precision (1e999): OpenFOAM's
//  tokeniser either traps its overflow (SIGFPE) or reports an ill-defined
//  entry that does not say why; name the line, the entry and the number
void outOfRangeNumbers(const Foam::fileName& file)
{
    using namespace Foam;
    std::ifstream in(file.c_str());
    std::string line;
    label lineNo = 0;
    bool inComment = false;
    while (std::getline(in, line))
    {
        ++lineNo;
        // Comments are not numbers
        std::string text;
        for (size_t k = 0; k < line.size(); ++k)
        {
            if (inComment)
            {
                if (line.compare(k, 2, "*/") == 0) { inComment = false; ++k; }
                continue;
            }
            if (line.compare(k, 2, "/*") == 0) { inComment = true; ++k; continue; }
            if (line.compare(k, 2, "//") == 0) break;
            text += line[k];
        }
        for (size_t k = 0; k < text.size(); )
        {
            const char ch = text[k];
            const bool starts =
                std::isdigit(static_cast<unsigned char>(ch))
             || (
                    (ch == '-' || ch == '+' || ch == '.')
                 && k + 1 < text.size()
                 && std::isdigit(static_cast<unsigned char>(text[k + 1]))
                );
            const bool boundary =
                k == 0
             || std::strchr(" \t(){};[]", text[k - 1]) != nullptr;
            if (!starts || !boundary)
            {
                ++k;
                continue;
            }
            const char* begin = text.c_str() + k;
            char* end = nullptr;
            errno = 0;
            const double v = std::strtod(begin, &end);
            const bool overflow = (errno == ERANGE && !(std::abs(v) < 1));
            if (overflow || !std::isfinite(v))
            {
                std::istringstream words(text);
                std::string key;
                words >> key;
                FatalErrorInFunction
                    << "Line " << lineNo << " of " << file << ", entry '"
                    << key.c_str() << "': the number "
                    << std::string(begin, static_cast<const char*>(end)).c_str()
                    << " is out of the range of double precision"
                    << exit(FatalError);
            }
            k += std::max<size_t>(1, end - begin);
        }
    }
}

} // End anonymous namespace


void Foam::SPH::dictionaryCheck::allowOnly
(
    const dictionary& dict,
    const wordList& valid
)
{
    const bool top = (&dict.parent() == &dictionary::null);
    setupChecks::checkEntries
    (
        dict,
        valid,
        top ? string::null : string("sub-dictionary '" + dict.dictName() + "'")
    );
}


void Foam::SPH::dictionaryCheck::finiteScalars(const dictionary& dict)
{
    for (const entry& e : dict)
    {
        if (e.isDict())
        {
            finiteScalars(e.dict());
            continue;
        }
        const ITstream& is = e.stream();
        for (const token& t : is)
        {
            if (t.isNumber() && !std::isfinite(t.number()))
            {
                FatalIOErrorInFunction(dict)
                    << "Entry '" << e.keyword() << "' of " << dict.name()
                    << " holds a number that is not finite (" << t.number()
                    << "): out of the range of double precision?"
                    << exit(FatalIOError);
            }
        }
    }
}


void Foam::SPH::dictionaryCheck::mustBeDict
(
    const dictionary& dict,
    const word& name
)
{
    setupChecks::optionalSubDict(dict, name);
}


bool Foam::SPH::dictionaryCheck::isAlternative
(
    const dictionary& dict,
    const word& key,
    const word& usual,
    const word& alternative
)
{
    const word value(dict.getOrDefault<word>(key, usual));
    if (value != usual && value != alternative)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' must be " << usual << " or "
            << alternative << ", found " << value << exit(FatalIOError);
    }
    return value == alternative;
}


bool Foam::SPH::dictionaryCheck::preRead
(
    const fileName& file,
    dictionary& dict
)
{
    IFstream is(file);
    if (!is.good())
    {
        return false;
    }

    // Floating-point traps off while reading: strtod's overflow of 1e999
    // would raise SIGFPE
    {
        setupChecks::fpeTrapPause pause;
        outOfRangeNumbers(file);
        dictionary read(is);
        dict.transfer(read);
    }

    dict.remove("FoamFile");
    finiteScalars(dict);
    return true;
}


void Foam::SPH::dictionaryCheck::checkControlDict(const fileName& casePath)
{
    dictionary cd;
    if (!preRead(casePath/"system"/"controlDict", cd))
    {
        return;  // Time reports the missing file
    }

    const auto positive = [&cd](const word& key, const bool required)
    {
        if (!cd.found(key))
        {
            if (required)
            {
                FatalIOErrorInFunction(cd)
                    << "Entry '" << key << "' not found in " << cd.name()
                    << exit(FatalIOError);
            }
            return;
        }
        const scalar v = cd.get<scalar>(key);
        if (!(v > 0))
        {
            FatalIOErrorInFunction(cd)
                << "Entry '" << key << "' must be positive, found " << v
                << " in " << cd.name() << exit(FatalIOError);
        }
    };
    positive("deltaT", true);
    positive("writeInterval", true);
    positive("maxDeltaT", false);
    positive("maxCo", false);

    // A word entry that must be one of 'valid'
    const auto knownWord =
        [&cd](const word& key, const word& deflt, const wordList& valid)
    {
        const word w(cd.getOrDefault<word>(key, deflt));
        if (!valid.found(w))
        {
            FatalIOErrorInFunction(cd)
                << "Entry '" << key << "': unknown " << w
                << " (valid: " << flatOutput(valid) << ")"
                << exit(FatalIOError);
        }
        return w;
    };

    const word writeControl
    (
        knownWord
        (
            "writeControl", "timeStep",
            {
                "timeStep", "runTime", "adjustableRunTime", "adjustable",
                "clockTime", "cpuTime"
            }
        )
    );
    if (writeControl == "timeStep")
    {
        const scalar wi = cd.get<scalar>("writeInterval");
        if (wi < 1 || wi != std::floor(wi))
        {
            FatalIOErrorInFunction(cd)
                << "Entry 'writeInterval' " << wi << " must be a whole number"
                << " of steps >= 1 with writeControl timeStep"
                << exit(FatalIOError);
        }
    }

    const word startFrom
    (
        knownWord
        (
            "startFrom", "latestTime", {"firstTime", "startTime", "latestTime"}
        )
    );
    const scalar endTime = cd.get<scalar>("endTime");
    if (startFrom == "startTime")
    {
        const scalar startTime = cd.get<scalar>("startTime");
        if (!(endTime > startTime))
        {
            FatalIOErrorInFunction(cd)
                << "Entry 'endTime' " << endTime << " is not after startTime "
                << startTime << " in " << cd.name() << ": nothing to run"
                << exit(FatalIOError);
        }
    }
    else if (endTime < 0)
    {
        FatalIOErrorInFunction(cd)
            << "Entry 'endTime' must not be negative, found " << endTime
            << " in " << cd.name() << exit(FatalIOError);
    }
    if (cd.found("writePrecision"))
    {
        const label wp = cd.get<label>("writePrecision");
        if (wp < 1 || wp > 30)
        {
            FatalIOErrorInFunction(cd)
                << "Entry 'writePrecision' must be 1..30, found " << wp
                << exit(FatalIOError);
        }
    }
    if (cd.found("purgeWrite") && cd.get<label>("purgeWrite") < 0)
    {
        FatalIOErrorInFunction(cd)
            << "Entry 'purgeWrite' must be >= 0" << exit(FatalIOError);
    }
}


// ************************************************************************* //
