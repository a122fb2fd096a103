// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "cloudIO.H"
#include "IFstream.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "dictionaryCheck.H"
#include "Tuple2.H"
#include "DynamicList.H"
#include "PstreamReduceOps.H"
#include <cstdio>
#include <unistd.h>
#include <sys/statvfs.h>
#include <cerrno>
#include <cstring>

// * * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

Foam::fileName Foam::SPH::cloudIO::cloudDir(const word& cloudName)
{
    return fileName("lagrangian")/cloudName;
}


Foam::vectorField Foam::SPH::cloudIO::readPositions(const fileName& file)
{
    IFstream is(file);
    if (!is.good())
    {
        FatalErrorInFunction
            << "Cannot open particle positions file " << file << nl
            << "    (write the initial particles first, e.g. with"
            << " sphSetParticles)"
            << exit(FatalError);
    }

    // Skip the FoamFile header
    token t(is);
    if (t.isWord() && t.wordToken() == "FoamFile")
    {
        dictionary header(is);
        if (header.getOrDefault<word>("format", "ascii") != "ascii")
        {
            FatalIOErrorInFunction(is)
                << "Only ascii legacy positions files are supported"
                << exit(FatalIOError);
        }
    }
    else
    {
        is.putBack(t);
    }

    const label n = readLabel(is);
    vectorField pos(n);
    is.readBegin("positions");
    for (label i = 0; i < n; ++i)
    {
        label celli;
        is >> pos[i] >> celli;
    }
    is.readEnd("positions");
    is.check(FUNCTION_NAME);
    return pos;
}


void Foam::SPH::cloudIO::writePositions
(
    const fileName& file,
    const vectorField& positions,
    const word& location
)
{
    errno = 0;
    OFstream os(file);
    os.precision(17);
    os  << "FoamFile\n{\n"
        << "    version     2.0;\n"
        << "    format      ascii;\n"
        << "    class       Cloud<passiveParticle>;\n"
        << "    location    \"" << location << "\";\n"
        << "    object      positions;\n"
        << "}\n\n";
    os  << positions.size() << nl << token::BEGIN_LIST << nl;
    for (const vector& p : positions)
    {
        os  << token::BEGIN_LIST << p.x() << token::SPACE << p.y()
            << token::SPACE << p.z() << token::END_LIST << " -1" << nl;
    }
    os  << token::END_LIST << nl;
    os.flush();
    if (!os.good())
    {
        writeFailed(file, fileName::null);
    }
}


bool Foam::SPH::cloudIO::found
(
    const Time& runTime,
    const word& instance,
    const word& cloudName,
    const word& name
)
{
    return isFile(runTime.path()/instance/cloudDir(cloudName)/name);
}


void Foam::SPH::cloudIO::writeCloud
(
    const Time& runTime,
    const fileName& instance,
    const word& timeName,
    const word& cloudName,
    const vectorField& positions,
    const vectorField& U,
    const scalarField& rho,
    const scalarField& p,
    const scalarField& mass,
    const labelField& type,
    const labelField& origId
)
{
    mkDir(runTime.path()/instance/cloudDir(cloudName));
    writePositions
    (
        runTime.path()/instance/cloudDir(cloudName)/"positions",
        positions,
        timeName/cloudDir(cloudName)
    );
    writeField(runTime, instance, timeName, cloudName, "U", U);
    writeField(runTime, instance, timeName, cloudName, "rho", rho);
    writeField(runTime, instance, timeName, cloudName, "p", p);
    writeField(runTime, instance, timeName, cloudName, "mass", mass);
    writeField(runTime, instance, timeName, cloudName, "type", type);
    writeField(runTime, instance, timeName, cloudName, "origId", origId);

    // <time>/uniform/lagrangian/<cloud>/cloudProperties: tells OpenFOAM's
    // Cloud (foamToVTK, ParaView's reader) that 'positions' is in the legacy
    // format; without it they look for 'coordinates' and find no particles
    const fileName uDir(runTime.path()/instance/"uniform"/cloudDir(cloudName));
    mkDir(uDir);
    OFstream os(uDir/"cloudProperties");
    os  << "FoamFile\n{\n"
        << "    version     2.0;\n"
        << "    format      ascii;\n"
        << "    class       dictionary;\n"
        << "    location    \"" << timeName/"uniform"/cloudDir(cloudName)
        << "\";\n"
        << "    object      cloudProperties;\n"
        << "}\n\n"
        << "geometry        positions;\n\n"
        << "processor0\n{\n    particleCount   " << positions.size()
        << ";\n}\n";
    os.flush();
    if (!os.good())
    {
        writeFailed(uDir/"cloudProperties", fileName::null);
    }
}


Foam::fileName Foam::SPH::cloudIO::writingDir
(
    const Time& runTime,
    const word& timeName
)
{
    return "." + timeName + ".writing";
}


void Foam::SPH::cloudIO::writeTimeDict
(
    const Time& runTime,
    const fileName& dir,
    const scalar value,
    const word& timeName,
    const label timeIndex,
    const scalar deltaT
)
{
    mkDir(runTime.path()/dir/"uniform");
    OFstream os(runTime.path()/dir/"uniform"/"time");
    os.precision(17);
    os  << "FoamFile\n{\n"
        << "    version     2.0;\n"
        << "    format      ascii;\n"
        << "    class       dictionary;\n"
        << "    location    \"" << timeName << "/uniform\";\n"
        << "    object      time;\n"
        << "}\n\n"
        << "value           " << value << ";\n"
        << "name            \"" << timeName << "\";\n"
        << "index           " << timeIndex << ";\n"
        << "deltaT          " << deltaT << ";\n"
        << "deltaT0         " << deltaT << ";\n";
    os.flush();
    if (!os.good())
    {
        writeFailed(runTime.path()/dir/"uniform"/"time", fileName::null);
    }
}


void Foam::SPH::cloudIO::commit(const Time& runTime, const word& timeName)
{
    const fileName from(runTime.path()/writingDir(runTime, timeName));
    const fileName to(runTime.path()/timeName);

    // Flush the files to disk before they become visible
    ::sync();

    if (isDir(to))
    {
        // Keep the previous version until the new one is in place
        const fileName old(runTime.path()/("." + timeName + ".old"));
        if (isDir(old)) rmDir(old);
        if (std::rename(to.c_str(), old.c_str()) != 0)
        {
            FatalErrorInFunction
                << "Cannot move " << to << " aside" << exit(FatalError);
        }
        if (std::rename(from.c_str(), to.c_str()) != 0)
        {
            FatalErrorInFunction
                << "Cannot rename " << from << " to " << to
                << exit(FatalError);
        }
        if (isDir(old)) rmDir(old);
    }
    else if (std::rename(from.c_str(), to.c_str()) != 0)
    {
        FatalErrorInFunction
            << "Cannot rename " << from << " to " << to << exit(FatalError);
    }
}


void Foam::SPH::cloudIO::recover(const fileName& casePath)
{
    for (const fileName& d : readDir(casePath, fileName::DIRECTORY))
    {
        const std::string& n = d;
        if (n.size() < 2 || n[0] != '.') continue;

        const auto ends = [&n](const std::string& suffix)
        {
            return
                n.size() > suffix.size()
             && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0;
        };

        if (ends(".writing"))
        {
            Info<< "Removing the unfinished write " << casePath/d << endl;
            rmDir(casePath/d);
        }
        else if (ends(".old"))
        {
            const fileName timeDir(casePath/n.substr(1, n.size() - 5));
            if (isDir(timeDir))
            {
                rmDir(casePath/d);
            }
            else
            {
                Info<< "Restoring " << timeDir << " from " << casePath/d
                    << endl;
                std::rename((casePath/d).c_str(), timeDir.c_str());
            }
        }
    }
}


void Foam::SPH::cloudIO::recoverParallel
(
    const fileName& processorPath,
    const fileName& casePath
)
{
    dictionary control;
    dictionaryCheck::preRead(casePath/"system"/"controlDict", control);
    if (control.getOrDefault<word>("startFrom", "startTime") != "latestTime")
    {
        return;
    }
    // This rank's numbered time directories
    DynamicList<Tuple2<scalar, fileName>> times;
    for (const fileName& d : readDir(processorPath, fileName::DIRECTORY))
    {
        scalar t;
        if (readScalar(d, t)) times.append(Tuple2<scalar, fileName>(t, d));
    }
    scalar latest = -GREAT;
    for (const auto& t : times) latest = max(latest, t.first());
    const scalar common = returnReduce(latest, minOp<scalar>());
    for (const auto& t : times)
    {
        if (t.first() > common)
        {
            Pout<< "Removing " << processorPath/t.second() << ": not every"
                << " rank wrote time " << t.second() << " (the run stopped"
                << " during the write); the run starts from the latest time"
                << " that all wrote" << endl;
            rmDir(processorPath/t.second());
        }
    }
}


void Foam::SPH::cloudIO::writeFailed
(
    const fileName& file,
    const fileName& unfinished,
    const string& writerMessage
)
{
    const int err = errno;
    std::string cause(err ? std::strerror(err) : "unknown cause");
    struct statvfs fs;
    unsigned long long freeBytes = 0;
    bool haveFree = false;
    if (::statvfs(file.path().c_str(), &fs) == 0)
    {
        freeBytes = (unsigned long long)(fs.f_bavail)*fs.f_frsize;
        haveFree = true;
        // errno may have been overwritten since the failed write; a file
        // system with less than 1 MiB left is the cause either way
        if (freeBytes < (1ull << 20))
        {
            cause = std::strerror(ENOSPC);
        }
    }

    // The unfinished directory goes (the given one, else the .writing
    // directory the file lies in); a committed one is never touched
    const auto isWriting = [](const fileName& d)
    {
        const std::string n(d.name());
        return n.size() > 8 && n.compare(n.size() - 8, 8, ".writing") == 0;
    };
    fileName dir(unfinished);
    if (dir.empty())
    {
        for (fileName d = file.path(); d.size() > 1; d = d.path())
        {
            if (isWriting(d)) { dir = d; break; }
            if (d.path() == d) break;
        }
    }
    fileName removed;
    if (dir.size() && isWriting(dir) && isDir(dir))
    {
        rmDir(dir);
        removed = dir;
    }

    FatalErrorInFunction
        << "Failed writing " << file << ": " << cause.c_str();
    if (haveFree)
    {
        FatalError
            << " (" << Foam::name(double(freeBytes)) << " bytes free on its file system)";
    }
    if (writerMessage.size())
    {
        FatalError<< nl << "    (the writer said: " << writerMessage.c_str() << ")";
    }
    if (removed.size())
    {
        FatalError<< nl << "    The unfinished write " << removed
            << " was removed";
    }
    FatalError
        << nl << "    The time directories written before are complete;"
        << " the run can restart from the latest of them." << exit(FatalError);
}


// ************************************************************************* //
