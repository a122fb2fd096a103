/*---------------------------------------------------------------------------*\
Application
    sphDecompose

Group
    grpParallelUtilities

Description
    Decomposes the particles of an sphFoam case into subdomains, as
    decomposePar decomposes a mesh: system/decomposeParDict names the
    number of subdomains and the method (simple, hierarchical, scotch,
    manual..., OpenFOAM's decompositionMethod with its coefficients), and
    the cloud of the selected time goes to

        processor<N>/<time>/lagrangian/<cloud>/    every field of the cloud
        processor<N>/<time>/uniform/               a copy of <time>/uniform

    The method decomposes the cells of a lattice of cellSize (default
    4 dx: about a kernel support) that hold particles, each weighted by
    its number of particles (fluid and wall) and connected to its 3^D - 1
    neighbours (the graph of scotch; the geometric methods take the cells'
    centres, the mean of their particles' positions); a particle goes to
    its cell's subdomain and keeps its order within it.  sphReconstruct
    puts the particles back together.

    Each processor directory is written into processor<N>/.<time>.writing
    and renamed into place when complete.

Usage
    \b sphDecompose [-time t | -latestTime] [-force] [-case dir]

    Options:
      - \par -time \<t\>
        The time to decompose (default: the latest time)

      - \par -force
        Remove existing processor directories first (else an error)

    system/decomposeParDict:
    \verbatim
    numberOfSubdomains  4;
    method              hierarchical;
    coeffs              { n (2 2 1); }
    cellSize            0.04;           // optional [m], default 4 dx
    \endverbatim

    Errors, before anything is written: a time without the cloud, existing
    processor directories (without -force), a cellSize that is not
    positive, and the method's own (an unknown method, coefficients that
    do not match numberOfSubdomains).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "OSspecific.H"
#include "decompositionMethod.H"
#include "cloudFields.H"
#include "cloudIO.H"
#include <map>
#include <array>
#include <cmath>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The cells of side s that hold particles: per particle its cell, per cell
//  its neighbours, the mean position and the number of particles
void latticeCells
(
    const vectorField& x,
    const label dim,
    const scalar s,
    labelList& cellOf,
    labelListList& cellCells,
    pointField& centres,
    scalarField& weights
)
{
    typedef std::array<long, 3> key;
    std::map<key, label> index;
    cellOf.setSize(x.size());
    DynamicList<key> keys;
    forAll(x, i)
    {
        key k{{0, 0, 0}};
        for (label d = 0; d < dim; ++d) k[d] = long(std::floor(x[i][d]/s));
        auto it = index.find(k);
        if (it == index.end())
        {
            it = index.emplace(k, keys.size()).first;
            keys.append(k);
        }
        cellOf[i] = it->second;
    }
    const label nCells = keys.size();
    centres.setSize(nCells, Zero);
    weights.setSize(nCells, 0);
    forAll(x, i)
    {
        centres[cellOf[i]] += x[i];
        weights[cellOf[i]] += 1;
    }
    forAll(centres, c) centres[c] /= weights[c];

    cellCells.setSize(nCells);
    const long dz = dim == 3 ? 1 : 0;
    forAll(keys, c)
    {
        DynamicList<label> nbrs;
        for (long a = -1; a <= 1; ++a)
        for (long b = -1; b <= 1; ++b)
        for (long e = -dz; e <= dz; ++e)
        {
            if (!a && !b && !e) continue;
            const key k{{keys[c][0] + a, keys[c][1] + b, keys[c][2] + e}};
            const auto it = index.find(k);
            if (it != index.end()) nbrs.append(it->second);
        }
        cellCells[c].transfer(nbrs);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Decompose the particles of an sphFoam case into processor"
        " directories (system/decomposeParDict, as decomposePar)"
    );
    argList::noParallel();
    argList::addOption("time", "t", "The time to decompose (default: latest)");
    argList::addBoolOption("latestTime", "Decompose the latest time (default)");
    argList::addBoolOption("force", "Remove existing processor directories");

    #include "setRootCase.H"
    #include "createTime.H"

    IOdictionary sphDict
    (
        IOobject
        (
            "sphProperties", runTime.constant(), runTime,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    const label dim = sphDict.get<label>("dimension");
    const scalar dx = sphDict.get<scalar>("dx");
    const word cloudName
    (
        sphDict.lookupOrDefault<word>("cloudName", "particles")
    );

    IOdictionary decompDict
    (
        IOobject
        (
            "decomposeParDict", runTime.system(), runTime,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    const label nDomains = decompositionMethod::nDomains(decompDict);
    const scalar cellSize = decompDict.lookupOrDefault<scalar>("cellSize", 4*dx);
    if (!(cellSize > 0) || !std::isfinite(cellSize))
    {
        FatalIOErrorInFunction(decompDict)
            << "Entry 'cellSize' must be a positive length [m], found "
            << cellSize << exit(FatalIOError);
    }

    // The time: -time, else the latest
    const word timeName(SPH::cloudFields::selectTime(runTime.times(), args));
    if (timeName.empty())
    {
        FatalErrorInFunction
            << "No time directory " << args.getOrDefault<word>("time", "")
            << " in " << runTime.path() << exit(FatalError);
    }
    const fileName cloudPath
    (
        runTime.path()/timeName/SPH::cloudIO::cloudDir(cloudName)
    );
    if (!isFile(cloudPath/"positions"))
    {
        FatalErrorInFunction
            << "Time " << timeName << " has no cloud " << cloudName
            << " (" << cloudPath << ")" << exit(FatalError);
    }

    // Existing processor directories
    const fileNameList procDirs
    (
        readDir(runTime.path(), fileName::DIRECTORY)
    );
    label nOld = 0;
    for (const fileName& d : procDirs)
    {
        if (d.startsWith("processor")) ++nOld;
    }
    if (nOld && !args.found("force"))
    {
        FatalErrorInFunction
            << "Case " << runTime.path() << " has " << nOld
            << " processor directories already: remove them or use -force"
            << exit(FatalError);
    }

    const SPH::cloudFields cloud(runTime, timeName, cloudName);

    labelList cellOf;
    labelListList cellCells;
    pointField centres;
    scalarField weights;
    latticeCells(cloud.positions(), dim, cellSize, cellOf, cellCells, centres, weights);

    autoPtr<decompositionMethod> method(decompositionMethod::New(decompDict));
    const labelList cellProc(method->decompose(cellCells, centres, weights));

    List<DynamicList<label>> members(nDomains);
    forAll(cellOf, i)
    {
        const label p = cellProc[cellOf[i]];
        if (p < 0 || p >= nDomains)
        {
            FatalErrorInFunction
                << "The method gave subdomain " << p << " of " << nDomains
                << abort(FatalError);
        }
        members[p].append(i);
    }

    Info<< "Decomposing time " << timeName << ": " << cloud.size()
        << " particles in " << centres.size() << " cells of " << cellSize
        << " m into " << nDomains << " subdomains ("
        << method->type() << ")" << nl;

    for (const fileName& d : procDirs)
    {
        if (d.startsWith("processor")) rmDir(runTime.path()/d);
    }
    const fileName uniformDir(runTime.path()/timeName/"uniform");
    forAll(members, p)
    {
        const fileName procName("processor" + Foam::name(p));
        const fileName writing(procName/("." + timeName + ".writing"));
        mkDir(runTime.path()/writing);
        cloud.subset(members[p]).write(runTime, writing, timeName, cloudName);
        if (isDir(uniformDir)) cp(uniformDir, runTime.path()/writing);
        mv(runTime.path()/writing, runTime.path()/procName/timeName);
        Info<< "    " << procName << ": " << members[p].size()
            << " particles" << nl;
    }

    Info<< "\nEnd\n" << endl;
    return 0;
}


// ************************************************************************* //
