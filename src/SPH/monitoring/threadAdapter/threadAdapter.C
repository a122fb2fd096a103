// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "threadAdapter.H"
#include <algorithm>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::threadAdapter::threadAdapter(const int maxThreads)
:
    maxThreads_(std::max(maxThreads, 1)),
    current_(maxThreads_),
    settled_(maxThreads_),
    lastRate_(0),
    settledRate_(0),
    probing_(false),
    windowsSinceProbe_(0),
    probeWindows_(firstProbeWindows),
    changes_(0),
    justChanged_(false),
    previousRate_(0),
    previousThreads_(maxThreads_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

int Foam::SPH::threadAdapter::endWindow(const double rate, const double cores)
{
    justChanged_ = false;
    if (maxThreads_ < 2) return current_;

    if (probing_)
    {
        probing_ = false;
        windowsSinceProbe_ = 0;
        if (rate > 1.1*settledRate_)
        {
            ++changes_;
            justChanged_ = true;
            previousRate_ = settledRate_;
            previousThreads_ = settled_;
            settled_ = current_;
            settledRate_ = rate;
            lastRate_ = rate;
            probeWindows_ = firstProbeWindows;
        }
        else
        {
            current_ = settled_;
            probeWindows_ = std::min(2*probeWindows_, int(maxProbeWindows));
        }
        return current_;
    }

    settledRate_ = std::max(rate, lastRate_);
    lastRate_ = rate;
    if (++windowsSinceProbe_ < probeWindows_) return current_;
    if (current_ > 1 && cores < 0.85*current_)
    {
        // Starved: one thread fewer
        probing_ = true;
        --current_;
    }
    else if (current_ < maxThreads_)
    {
        // Perhaps the other process is gone
        probing_ = true;
        ++current_;
    }
    return current_;
}


// ************************************************************************* //
