/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::parallelDomain

Description
    The subdomains of a parallel run (mpirun -np N sphFoam -parallel) and the
    particles' traffic between them, on OpenFOAM's Pstream.

    Ownership: the domain is covered by a lattice of cells of side
    S >= R + skin (R the kernel support, skin dx/2: a particle moves a
    tenth of that in a step), S >= cellSize of system/decomposeParDict
    (default 4 dx).  Each cell belongs to one rank:
    the cells that hold particles are decomposed by the dictionary's method
    (OpenFOAM's decompositionMethod: simple, hierarchical, scotch, manual,
    ...) with their particle counts as weights and their 3^D - 1 neighbours
    as the graph; an empty cell takes the rank of the nearest cell that has
    one (breadth first over the lattice), so that particles may move into
    it.  A particle belongs to the rank of its cell.

    Each step (sphSystemD::evolve), before the step's backup:
      - migrate(): periodic positions are wrapped into the domain (here
        only: a particle wrapped within a step would jump away from its
        rank's cells), and the particles whose cell belongs to another rank
        are sent there with every field (the rates of the last step too);
      - balance(): when the largest rank holds more than (1 + threshold)
        times the mean number of particles, the cells are decomposed again
        with the present counts and the particles migrate.
    Within the step a particle moves less than the skin (checked: a larger
    move is an error, not a silently missed neighbour), so each rank's pair
    loops see every neighbour of its particles in its halos:
      - buildHalos() (each evaluation, after the cell order): every owned
        particle within R + skin of a cell of rank r is sent to r, shifted by
        +-L where the lattice wraps along a periodic direction (an image for
        its own rank is a local halo, as in serial);
      - refresh() (through particleSet::updateHalos, after the state and
        the pre-passes): the same particles again with their new values;
      - reverseOr(): flags set on halo entries go back to their owners
        (the Adami pre-pass's near-wall flags).
    Every exchange is collective: each rank calls it, with or without
    particles to send.

    Entries of system/decomposeParDict read here (besides the method's own):
    \table
        Property           | Description                           | Required | Default
        numberOfSubdomains | must equal the number of ranks        | yes |
        method             | decompositionMethod                   | yes |
        cellSize           | lattice cell side [m] (at least R + dx/2) | no | 4 dx
        balanceThreshold   | re-decompose above this imbalance (0: never) | no | 0.1
        wallWeight         | a wall particle's load against a fluid one's | no | 1
    \endtable

    The load of a rank is its number of fluid particles plus wallWeight
    times its wall particles: the decomposition's weights and the imbalance
    that balancing compares with balanceThreshold.  A wall particle costs
    less than a fluid one (the wall pre-pass only, where fluid is near);
    wallWeight 1, the default, balances the particle counts.

SourceFiles
    parallelDomain.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_parallelDomain_H
#define SPH_parallelDomain_H

#include "particleSet.H"
#include "periodicHalos.H"
#include "IOdictionary.H"
#include "Time.H"
#include <vector>
#include <array>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D>
class parallelDomain
:
    public remoteHalos<D>
{
public:

    typedef Vec<D> vec;

    //- Counts of the traffic, summed over the run (this rank's)
    struct traffic
    {
        double haloSent = 0;        // halo particles sent (builds and refreshes)
        double haloBytes = 0;
        double migrated = 0;        // particles sent by migration
        double exchanges = 0;       // collective exchanges
        double seconds = 0;         // wall time in them
        label balances = 0;         // re-decompositions
    };


private:

    // Settings

        //- system/decomposeParDict (read on every rank)
        IOdictionary decompDict_;

        //- The domain and its periodic directions
        const periodicBox<D> box_;

        //- Kernel support and the largest move within a step [m]
        const double R_;
        const double skin_;

        //- Re-decompose above this imbalance (0: never)
        double balanceThreshold_;

        //- A wall particle's load against a fluid particle's
        double wallWeight_;


    // Lattice

        std::array<label, D> n_;
        vec side_;
        vec invSide_;
        label nCells_;

        //- The rank of each cell
        labelList owner_;

        //- Per cell (CSR: targetStart_[c] to targetStart_[c + 1]) the
        //  cells around it (its 3^D stencil, wrapped along periodic
        //  directions, with the shift across a periodic face): where a
        //  particle in the cell may have to go as a halo.  Empty for the
        //  cells whose stencil is all this rank's and does not wrap: their
        //  particles are skipped at once
        labelList targetStart_;
        struct target
        {
            label cell;
            label rank;
            vec shift;
        };
        std::vector<target> targets_;


    // Halo plan (this rank's, rebuilt each evaluation)

        //- Per rank: the owned entries sent and their shifts
        std::vector<std::vector<label>> sendIdx_;
        std::vector<std::vector<vec>> sendShift_;

        //- Per rank: where its entries start in the particle set, and how
        //  many
        std::vector<label> recvStart_;
        std::vector<label> recvCount_;

        traffic traffic_;

        //- Per rank the values to send and those received (kept between
        //  exchanges: their capacity is reused)
        std::vector<std::vector<double>> send_;
        std::vector<std::vector<double>> recv_;


    // Private Member Functions

        //- The cell of x (clamped to the lattice; wrapped along periodic
        //  directions) as lattice indices, and its flat index
        std::array<label, D> cellIndices(const vec& x) const;
        label flat(const std::array<label, D>& c) const;

        //- targetStart_ and targets_ from owner_
        void makeTargets();

        //- Doubles per particle record (every field of the set)
        static label recordSize(const particleSet<D>& ps);

        //- The extra fields of a set, in record order (map order)
        struct fieldTable
        {
            std::vector<double*> scalars;
            std::vector<vec*> vectors;
            explicit fieldTable(particleSet<D>& ps);
        };
        static void pack
        (
            const particleSet<D>& ps, const fieldTable& f, const label i,
            const vec& shift, double* r
        );
        static void unpack
        (
            particleSet<D>& ps, const fieldTable& f, const label k,
            const double* r
        );

        //- Drop the owned entries with keep false, the last entries moved
        //  into their places (no reordering of the whole set)
        static void removeOwned(particleSet<D>& ps, const std::vector<bool>& keep);

        //- Send send_[p] to each rank p, receive recv_[p] from each (the
        //  sizes first, then the values straight from and into the buffers)
        void exchange();

        //- Append the records of recv_ to the set (the owned part when
        //  owned, else halos); records per rank in recvStart_/recvCount_
        //  when halos
        label append(particleSet<D>& ps, const bool owned);


public:

    //- Construct for the domain box, support R and spacing dx; reads and
    //  checks system/decomposeParDict (numberOfSubdomains against the
    //  number of ranks)
    parallelDomain
    (
        const Time& runTime,
        const periodicBox<D>& box,
        const double R,
        const double dx
    );

    virtual ~parallelDomain() = default;


    // Member Functions

        //- The cells' ranks from the particles' present counts (collective)
        void decompose(const particleSet<D>& ps);

        //- Send the owned particles whose cell is another rank's to it;
        //  returns the number moved over all ranks (collective)
        label migrate(particleSet<D>& ps);

        //- Re-decompose and migrate when the imbalance passes the
        //  threshold; returns whether it did (collective)
        bool balance(particleSet<D>& ps, const label step);

        //- The halos of the owned particles (those the set had are
        //  dropped): local images and those from other ranks.
        //  x0: the owned positions at the last migration (empty: no check)
        void buildHalos
        (
            particleSet<D>& ps,
            const std::vector<vec>& x0
        );

        //- remoteHalos
        virtual void refresh(particleSet<D>& ps);
        virtual void reverseOr(std::vector<std::uint8_t>& flags);

        //- The rank that owns position x
        label ownerOf(const vec& x) const;

        //- Lattice cells and side (for the log)
        label nCells() const { return nCells_; }
        const vec& side() const { return side_; }

        //- The largest rank's load (a particle count, say) over the mean,
        //  less one (collective)
        static double imbalance(const scalar load);

        //- The largest rank's load (fluid plus wallWeight walls) over the
        //  mean (collective)
        double loadImbalance(const particleSet<D>& ps) const;

        const traffic& counts() const { return traffic_; }

        //- The run's traffic per step, in the log (collective)
        void report(const label steps, const double runSeconds) const;
};


} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
