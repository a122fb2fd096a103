/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::parallelDomain

Description
    The subdomains of a parallel run (mpirun -np N sphFoam -parallel) and the
    particles' traffic between them, on OpenFOAM's Pstream.

    Ownership: the domain is covered by a lattice of cells of side
    S >= R + skin (R the kernel support, skin dx/2 unless given: a particle
    moves a tenth of dx/2 in a step), S >= cellSize of
    system/decomposeParDict (default 4 dx).  Each cell belongs to one rank:
    the cells that hold particles are decomposed by the dictionary's method
    (OpenFOAM's decompositionMethod: simple, hierarchical, scotch, manual,
    ...) with their particle counts as weights and their 3^D - 1 neighbours
    as the graph; an empty cell takes the rank of the nearest cell that has
    one (breadth first over the lattice), so that particles may move into
    it.  A particle belongs to the rank of its cell.

    The halos are Verlet lists: made by a scan of the positions and kept,
    with fresh values at each evaluation, while the particles stay within
    the skin.  Let A be the largest move of a particle since the last
    migration and A_s its value at the last scan: a particle of another
    rank whose halo scan left it out was then further than R + skin from
    this rank's cells, and has moved less than A + A_s since, while this
    rank's particles are within A of its cells; so the lists hold every
    neighbour while 2 A + A_s <= skin.
      - update() (each step, sphSystemD::evolve, before the step's
        backup): when 2 A + A_s passes skin/2 (or at a write step, or when
        asked), periodic positions are wrapped into the domain (here only:
        a wrapped particle would jump away from its rank's cells), the
        particles whose cell belongs to another rank are sent there with
        every field (the rates of the last step too), and when the largest
        rank's load passes (1 + threshold) times the mean, the cells are
        decomposed again with the present loads and the particles migrate;
      - updateHalos() (each evaluation, after the cell order): the halos
        again from the same lists while 2 A + A_s <= skin, else a scan:
        every owned particle within R + skin of a cell of rank r is sent to
        r, shifted by +-L where the lattice wraps along a periodic direction
        (an image for its own rank is a local halo, as in serial).  A > skin
        at a scan (a particle that moved more than about 3/4 of the skin
        within a step) is an error, never a silently missed neighbour;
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
        cellSize           | lattice cell side [m] (at least R + skin) | no | 4 dx
        skin               | margin of the halo lists [m]          | no | dx/2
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
        double migrations = 0;      // migration passes (update())
        double scans = 0;           // halo scans (the others reuse lists)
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

        //- Kernel support and the skin of the halo lists [m]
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
        //  cells whose stencil is all this rank's and does not wrap (their
        //  particles are skipped at once) and for the other ranks' cells
        //  that are not next to this rank's (none of its particles gets
        //  there: they move less than a cell from their rank's cells)
        labelList targetStart_;
        struct target
        {
            label cell;
            label rank;
            vec shift;
        };
        std::vector<target> targets_;


    // Halo lists (this rank's, made by a scan, kept within the skin)

        //- The owned positions at the last migration
        std::vector<vec> xm_;

        //- The largest move since the migration at the last scan (A_s)
        double scanMove_;

        //- Whether the lists hold the present owned particles' halos
        bool listsValid_;

        //- Per rank: the owned entries sent and their shifts
        std::vector<std::vector<label>> sendIdx_;
        std::vector<std::vector<vec>> sendShift_;

        //- The local images (periodic): owned entry and shift
        std::vector<label> imageIdx_;
        std::vector<vec> imageShift_;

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

        //- The largest distance of an owned particle from its position at
        //  the last migration, over all ranks (A; collective)
        double largestMove(const particleSet<D>& ps) const;

        //- The lists from the present positions
        void scan(const particleSet<D>& ps);

        //- The listed particles' records into send_ (their present values)
        void packLists(particleSet<D>& ps);

        //- The halos from the lists: local images, then the other ranks'
        //  particles (collective)
        void sendHalos(particleSet<D>& ps);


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

        //- Send the owned particles whose cell is another rank's to it
        //  (the halo lists are then made again); returns the number moved
        //  over all ranks (collective)
        label migrate(particleSet<D>& ps);

        //- Re-decompose and migrate when the imbalance passes the
        //  threshold; returns whether it did (collective)
        bool balance(particleSet<D>& ps, const label step);

        //- At a step's start: migrate (and balance) when the halo lists are
        //  near the end of their skin (2 A + A_s > skin/2), or when forced;
        //  returns whether it did (collective)
        bool update(particleSet<D>& ps, const label step, const bool force);

        //- The halos of the owned particles (those the set had are
        //  dropped): from the lists, or from a scan where the particles
        //  have moved too far for them (collective)
        void updateHalos(particleSet<D>& ps);

        //- The owned particles were reordered: new entry k is old entry
        //  order[k] (particleSet::permute)
        void permute(const std::vector<label>& order);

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
