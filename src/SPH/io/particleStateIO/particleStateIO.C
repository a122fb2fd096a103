// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "particleStateIO.H"
#include "cloudIO.H"
#include "OSspecific.H"
#include "FlatOutput.H"
#include "StringStream.H"
#include "OFstream.H"
#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<int D>
Foam::SPH::particleStateIO<D>::particleStateIO
(
    const Time& runTime,
    const sphSettings& settings,
    const IOdictionary& dict,
    particleSet<D>& ps
)
:
    runTime_(runTime),
    settings_(settings),
    dict_(dict),
    ps_(ps),
    dx_(settings.dx()),
    zPlane_(0),
    ratesRead_(false)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<int D>
void Foam::SPH::particleStateIO<D>::readPositions()
{
    const word instance(runTime_.timeName());
    const fileName dir(runTime_.path()/instance/cloudIO::cloudDir(settings_.cloudName()));

    const vectorField pos(cloudIO::readPositions(dir/"positions"));
    const label n = pos.size();

    ps_.resize(n);
    ps_.nOwned = n;

    for (label i = 0; i < n; ++i)
    {
        for (int d = 0; d < D; ++d) ps_.x[i][d] = pos[i][d];
    }
    if (n)
    {
        scalar zLo = pos[0].z(), zHi = pos[0].z();
        for (label i = 0; i < n; ++i)
        {
            zLo = std::min(zLo, pos[i].z());
            zHi = std::max(zHi, pos[i].z());
        }
        const bool planar =
            zHi - zLo <= 1e-9*std::max(1.0, std::abs(zLo));
        if (D == 2 && !planar)
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'dimension' is 2, but the particles of "
                << dir/"positions" << " span z = " << zLo << " to " << zHi
                << ": a 2D case needs every particle in one z plane"
                << " (set dimension 3 for a 3D set-up)" << exit(FatalIOError);
        }
        if (D == 3 && planar && n > 1)
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'dimension' is 3, but every particle of "
                << dir/"positions" << " lies in the plane z = " << zLo
                << ": a 2D set-up (set dimension 2, or make the particles"
                << " for 3D)" << exit(FatalIOError);
        }
        zPlane_ = pos[0].z();
    }
}


template<int D>
void Foam::SPH::particleStateIO<D>::readFields()
{
    const word instance(runTime_.timeName());
    const fileName dir(runTime_.path()/instance/cloudIO::cloudDir(settings_.cloudName()));
    const label n = ps_.nOwned;

    // A time directory written by sphFoam (it has uniform/time) must be
    // complete: a missing field there is an error, not a default.  type and
    // rho are required in any start time (without them every wall particle
    // would become fluid and a hydrostatic set-up would be lost); U, mass
    // and origId are optional, and the log says which defaults are used.
    const bool restart = isFile(runTime_.path()/instance/"uniform"/"time");
    wordList defaulted;

    labelField type;
    if (cloudIO::readField(runTime_, instance, settings_.cloudName(), "type", type, n, true))
    {
        for (label i = 0; i < n; ++i)
        {
            if (type[i] != fluidParticle && type[i] != wallParticle)
            {
                FatalErrorInFunction
                    << "Field " << dir/"type" << ": particle " << i
                    << " has type " << type[i]
                    << " (0 = fluid, 1 = wall)" << exit(FatalError);
            }
            ps_.type[i] = std::uint8_t(type[i]);
        }
    }

    scalarField rho;
    cloudIO::readField(runTime_, instance, settings_.cloudName(), "rho", rho, n, true);
    for (label i = 0; i < n; ++i) ps_.rho[i] = rho[i];

    scalarField mass;
    if (cloudIO::readField(runTime_, instance, settings_.cloudName(), "mass", mass, n, restart))
    {
        for (label i = 0; i < n; ++i) ps_.m[i] = mass[i];
    }
    else
    {
        const scalar V = std::pow(dx_, D);
        for (label i = 0; i < n; ++i) ps_.m[i] = ps_.rho[i]*V;
        defaulted.append("mass = rho dx^" + Foam::name(D));
    }

    vectorField U;
    if (cloudIO::readField(runTime_, instance, settings_.cloudName(), "U", U, n, restart))
    {
        for (label i = 0; i < n; ++i)
        {
            for (int d = 0; d < D; ++d) ps_.U[i][d] = U[i][d];
        }
    }
    else
    {
        defaulted.append("U = 0");
    }

    labelField id;
    if (cloudIO::readField(runTime_, instance, settings_.cloudName(), "origId", id, n, restart))
    {
        for (label i = 0; i < n; ++i) ps_.id[i] = id[i];
    }
    else
    {
        for (label i = 0; i < n; ++i) ps_.id[i] = i;
        defaulted.append("origId = index");
    }
    if (defaulted.size())
    {
        Info<< "Optional particle fields not in " << dir << ": "
            << flatOutput(defaulted) << endl;
    }

    // Rates of the last step, for an exact restart of kickDriftKick
    ps_.addVector("dUdt");
    ps_.addScalar("dRhodt");
    ps_.addScalar("V");
    if (settings_.scheme().ratesInState())
    {
        vectorField a;
        scalarField dr;
        if
        (
            cloudIO::readField(runTime_, instance, settings_.cloudName(), "dUdt", a, n, false)
         && cloudIO::readField(runTime_, instance, settings_.cloudName(), "dRhodt", dr, n, false)
        )
        {
            auto& av = ps_.vectorField("dUdt");
            auto& rv = ps_.scalarField("dRhodt");
            for (label i = 0; i < n; ++i)
            {
                for (int d = 0; d < D; ++d) av[i][d] = a[i][d];
                rv[i] = dr[i];
            }
            ratesRead_ = true;
        }
    }

    for (label i = 0; i < n; ++i) ps_.Uw[i] = ps_.U[i];
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<int D>
void Foam::SPH::particleStateIO<D>::read()
{
    readPositions();
    readFields();
}


template<int D>
void Foam::SPH::particleStateIO<D>::write
(
    const particleSet<D>& ps,
    const scalar zPlane,
    const scalar t,
    const word& timeName,
    const label timeIndex,
    const scalar dt,
    const dictionary& bodies,
    const dictionary& openBoundaries
) const
{
    const fileName tmp(cloudIO::writingDir(runTime_, timeName));

    // OpenFOAM's streams stop the run with an IOerror from inside a write
    // that fails (a full disk): caught, so that the unfinished directory is
    // removed and the cause named; the committed time directories are
    // untouched
    const bool throwing = FatalError.throwExceptions(true);
    const bool ioThrowing = FatalIOError.throwExceptions(true);
    try
    {
        if (isDir(runTime_.path()/tmp)) rmDir(runTime_.path()/tmp);
        mkDir(runTime_.path()/tmp/cloudIO::cloudDir(settings_.cloudName()));

        const label n = ps.nOwned;
        vectorField pos(n), U(n);
        scalarField rho(n), p(n), m(n);
        labelField type(n), id(n);
        // Packing into OpenFOAM fields: every particle on its own
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            vector xi(Zero), ui(Zero);
            for (int d = 0; d < D; ++d)
            {
                xi[d] = ps.x[i][d];
                ui[d] = ps.U[i][d];
            }
            if (D == 2) xi.z() = zPlane;
            pos[i] = xi;
            U[i] = ui;
            rho[i] = ps.rho[i];
            p[i] = ps.p[i];
            m[i] = ps.m[i];
            type[i] = ps.type[i];
            id[i] = ps.id[i];
        }

        cloudIO::writeCloud
        (
            runTime_, tmp, timeName, settings_.cloudName(), pos, U, rho, p, m, type, id
        );

        if (settings_.scheme().ratesInState())
        {
            const auto ia = ps.vectors.find("dUdt");
            const auto ir = ps.scalars.find("dRhodt");
            if (ia != ps.vectors.end() && ir != ps.scalars.end())
            {
                vectorField a(n, Zero);
                scalarField dr(n);
                #pragma omp parallel for schedule(static)
                for (label i = 0; i < n; ++i)
                {
                    for (int d = 0; d < D; ++d) a[i][d] = ia->second[i][d];
                    dr[i] = ir->second[i];
                }
                cloudIO::writeField(runTime_, tmp, timeName, settings_.cloudName(), "dUdt", a);
                cloudIO::writeField(runTime_, tmp, timeName, settings_.cloudName(), "dRhodt", dr);
            }
        }

        // The bodies of the moving walls' particles (movingWalls.H) and
        // the open boundaries of the buffer particles (openBoundarySet.H)
        for (const char* name : {"body", "openBoundary"})
        {
            const auto ib = ps.scalars.find(name);
            if (ib == ps.scalars.end()) continue;
            labelField index(n);
            for (label i = 0; i < n; ++i) index[i] = label(ib->second[i]);
            cloudIO::writeField(runTime_, tmp, timeName, settings_.cloudName(), name, index);
        }

        cloudIO::writeTimeDict(runTime_, tmp, t, timeName, timeIndex, dt);

        // The floating bodies' and the open boundaries' own states
        const std::pair<const char*, const dictionary*> states[] =
        {
            {"sphBodies", &bodies}, {"sphOpenBoundaries", &openBoundaries}
        };
        for (const auto& st : states)
        {
            if (st.second->empty()) continue;
            const fileName file(runTime_.path()/tmp/"uniform"/st.first);
            OFstream os(file);
            os.precision(17);
            os  << "FoamFile\n{\n"
                << "    version     2.0;\n"
                << "    format      ascii;\n"
                << "    class       dictionary;\n"
                << "    location    \"" << timeName << "/uniform\";\n"
                << "    object      " << st.first << ";\n"
                << "}\n\n";
            st.second->write(os, false);
            os.flush();
            if (!os.good()) cloudIO::writeFailed(file, fileName::null);
        }
    }
    catch (const Foam::error& err)
    {
        const int errNo = errno;
        FatalError.throwExceptions(throwing);
        FatalIOError.throwExceptions(ioThrowing);
        errno = errNo;
        cloudIO::writeFailed(runTime_.path()/tmp, runTime_.path()/tmp, err.message());
    }
    FatalError.throwExceptions(throwing);
    FatalIOError.throwExceptions(ioThrowing);
    cloudIO::commit(runTime_, timeName);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<int D>
Foam::string Foam::SPH::particleStateIO<D>::keepLastGood
(
    particleSet<D>& backup,
    const scalar zPlane,
    const scalar backupTime,
    const label backupIndex,
    const scalar dt,
    const word& startTimeName,
    const label lastWriteIndex,
    const dictionary& bodies,
    const dictionary& openBoundaries
) const
{
    const word tn(runTime_.timeName(backupTime));
    OStringStream where;
    if (tn == startTimeName || backupIndex == runTime_.startTimeIndex())
    {
        where
            << "is the start time " << startTimeName
            << ", whose files are unchanged";
    }
    else if (backupIndex == lastWriteIndex)
    {
        where << "was written at the last write time, " << runTime_.path()/tn;
    }
    else
    {
        backup.clearHalos();
        write
        (
            backup, zPlane, backupTime, tn, backupIndex, dt, bodies,
            openBoundaries
        );
        where << "was written to " << runTime_.path()/tn;
    }
    return where.str();
}


// * * * * * * * * * * * * * * Explicit Instantiation  * * * * * * * * * * //

template class Foam::SPH::particleStateIO<2>;
template class Foam::SPH::particleStateIO<3>;

// ************************************************************************* //
