// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "caseLock.H"
#include "error.H"
#include "IOstreams.H"
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <cstdlib>
#include <string>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const char* const Foam::SPH::caseLock::fileName_ = ".sphFoam.lock";

namespace
{
    // The lock to release at exit(): FatalError ends the run through exit(),
    // which skips the destructors of main's locals
    Foam::SPH::caseLock* heldLock = nullptr;

    void releaseAtExit()
    {
        if (heldLock) heldLock->release();
    }

    std::string readHolder(const int fd)
    {
        char buf[256];
        const ssize_t n = ::pread(fd, buf, sizeof(buf) - 1, 0);
        if (n <= 0) return std::string();
        buf[n] = '\0';
        std::string s(buf);
        while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
        {
            s.pop_back();
        }
        return s;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::caseLock::caseLock(const fileName& casePath, const word& who)
:
    file_(casePath/fileName_),
    fd_(-1)
{
    // Open and lock; retry if the file was removed (by the holder ending)
    // between our open and our lock, so that the lock held is on the file
    // that the path names
    for (int attempt = 0; ; ++attempt)
    {
        fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd_ < 0)
        {
            FatalErrorInFunction
                << "Cannot create the lock file " << file_ << ": "
                << std::strerror(errno) << nl
                << "    (is the case directory writable?)" << exit(FatalError);
        }

        if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
        {
            const std::string holder(readHolder(fd_));
            ::close(fd_);
            fd_ = -1;
            FatalErrorInFunction
                << "The case " << casePath << " is being run by another"
                << " process (" << (holder.empty() ? std::string("unknown") : holder).c_str()
                << "; lock file " << file_ << ")." << nl
                << "    One run per case: wait for it to end or stop it, or"
                << " copy the case to run it twice." << exit(FatalError);
        }

        struct stat held, named;
        if
        (
            ::fstat(fd_, &held) == 0
         && ::stat(file_.c_str(), &named) == 0
         && held.st_ino == named.st_ino
         && held.st_dev == named.st_dev
        )
        {
            break;
        }
        ::close(fd_);
        fd_ = -1;
        if (attempt > 100)
        {
            FatalErrorInFunction
                << "Cannot lock " << file_ << ": it keeps being replaced"
                << exit(FatalError);
        }
    }

    // Nobody holds it: a file left by a run that died is stale
    const std::string old(readHolder(fd_));
    if (!old.empty())
    {
        Info<< "Taking over the stale lock " << file_ << " (" << old.c_str()
            << ", no longer running)" << endl;
    }

    char host[256] = "";
    ::gethostname(host, sizeof(host) - 1);
    const std::string me
    (
        who + " pid " + std::to_string(::getpid()) + " on " + host + "\n"
    );
    if
    (
        ::ftruncate(fd_, 0) != 0
     || ::pwrite(fd_, me.data(), me.size(), 0) != ssize_t(me.size())
    )
    {
        const int err = errno;
        ::close(fd_);
        fd_ = -1;
        FatalErrorInFunction
            << "Cannot write the lock file " << file_ << ": "
            << std::strerror(err) << exit(FatalError);
    }

    heldLock = this;
    static bool registered = false;
    if (!registered)
    {
        std::atexit(releaseAtExit);
        registered = true;
    }
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * //

Foam::SPH::caseLock::~caseLock()
{
    release();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::SPH::caseLock::release()
{
    if (fd_ >= 0)
    {
        // Remove while still holding it, so that no other run can have
        // locked the file that is removed
        ::unlink(file_.c_str());
        ::flock(fd_, LOCK_UN);
        ::close(fd_);
        fd_ = -1;
    }
    if (heldLock == this) heldLock = nullptr;
}


// ************************************************************************* //
