/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::particlePacking

Description
    Particle packing of Colagrossi, Bouscasse, Antuono & Marrone, "Particle
    packing algorithm for SPH schemes", Comput. Phys. Commun. 183 (2012)
    1641-1653: the particles of a lattice cut by the geometry are moved by a
    damped pseudo-dynamics driven by a uniform background pressure p_b,

        du_i/dt = -(2 p_b/rho0) grad Gamma_i - beta u_i,   dx_i/dt = u_i

    with grad Gamma_i = sum_j grad_i W_ij V_j (fluid, wall and frozen
    neighbours j).  -grad Gamma points toward the voids, so particles drift
    from crowded places into gaps until Gamma_i = sum_j W_ij V_j is uniform;
    the symmetric WCSPH pressure gradient with p = p_b reduces to this force
    (the "implicit packing" of p grad Gamma in the lecture notes).  Units
    are scaled so that sqrt(2 p_b/rho0) = 1: the pseudo time step is
    dt = CFL h and beta = damping/h.  The damping is semi-implicit,
    u <- (u + dt a)/(1 + beta dt), and a step is capped at maxStep dx.

    Set-up (generate()):
      - a lattice origin + (i + 1/2) dx covers the regions; a point strictly
        inside a fluid region is a fluid particle, one inside a wall region
        a wall particle when its depth delta below the wall region's surface
        is less than 'layers' dx; a point inside both stops with a
        FatalIOError (overlapping regions), as does a region with no
        particle;
      - wall particles are moved along the surface normal onto the layer
        surfaces at depth (k + 1/2) dx, k = floor(delta/dx) (body-fitted
        layers at dx/2, 3dx/2, ...); 'layers' defaults to ceil(R/dx), R the
        kernel support, so that a fluid particle on the wall sees a full
        kernel;
      - freeSurface frozen: the lattice points outside every region within
        R of one are a frozen layer, fixed during the packing, counted in
        Gamma and dropped from the output, so that a free surface is packed
        as if the fluid continued (the frozen-layer variant).

    Constraints during the packing: fluid particles stay inside their
    region (a particle that crosses its surface is put back on it and loses
    its outward velocity; the geometry is asked only once a particle has
    moved further than its distance to the surface at the last ask); wall
    particles move only tangentially and are projected back onto their
    layer surface (moveWalls yes, the default), or stay where they were put
    (moveWalls no).  Wall particles that were already on their layer (flat
    walls aligned with the lattice) do not move either.

    Frozen particles (fixed, counted in Gamma, not written): the wall
    lattice points below the wall layers down to a further R (so that the
    deepest wall layer sees a full kernel), and with freeSurface frozen the
    lattice points outside every region within R of one (a free surface,
    and the outer faces of the walls).

    Stops when max |Gamma_i - 1| < tolGamma and max |grad Gamma_i| h <
    tolGradGamma over the fluid particles, or after maxIter iterations.

    Metrics (metrics()): Gamma mean/std/min/max of all fluid particles and
    of the interior, near-wall (a wall particle within R) and near-free-
    surface (a frozen particle within R) ones, of the wall particles, max
    |grad Gamma| h over the fluid, and the minimum pair distance over dx
    (pairs with a fluid particle, and all pairs of fluid and wall
    particles).  Volumes are V = dx^D throughout.

Usage
    The dictionary of the sphPacking utility (system/sphPackingDict):
    \verbatim
    origin          (0 0 0);        // lattice origin
    regions
    {
        body
        {
            type    wall;           // fluid | wall
            shape   { type cylinder; centre (0.5 0.3 0); radius 0.1; }
            // layers 4;            // wall layers (default ceil(R/dx))
            // velocity { type uniform; U (0 0 0); }   // wall velocity
        }
        water
        {
            type    fluid;
            shape
            {
                type        difference;
                from        { type box; min (0 0 0); max (1 0.6 0); }
                subtract    { body { type cylinder; centre (0.5 0.3 0); radius 0.1; } }
            }
            velocity { type expression; U "vector(-(y - 0.3), x - 0.5, 0)"; }
            pressure { type expression; p "500*(1 - sqr(x - 0.5))"; }
        }
    }
    packing
    {
        maxIter         3000;
        tolGamma        0.005;
        tolGradGamma    0.001;
        CFL             0.2;
        damping         1;
        maxStep         0.1;
        moveWalls       yes;
        freeSurface     frozen;     // frozen | none
        logInterval     100;
        sortInterval    20;
    }
    \endverbatim

    \table
        Property     | Description                                    | Required | Default
        origin       | lattice origin [m]                             | no  | (0 0 0)
        regions      | dictionary of regions                          | yes |
        type         | fluid or wall                                  | yes |
        shape        | the region's shape (see Foam::SPH::shape)      | yes |
        layers       | wall particle layers                           | no  | ceil(R/dx)
        velocity     | initial velocity (wall: the wall's velocity)   | no  | zero
        pressure     | initial pressure of a fluid region, on top of the background and hydrostatic ones | no | none
        maxIter      | iteration limit                                | no  | 3000
        tolGamma     | stop: max fluid abs(Gamma - 1) below this      | no  | 0.005
        tolGradGamma | stop: max fluid abs(grad Gamma) h below this   | no  | 0.001
        CFL          | pseudo time step over h                        | no  | 0.2
        damping      | beta h, velocity damping                       | no  | 1
        maxStep      | largest move of a particle in a step over dx   | no  | 0.1
        moveWalls    | pack the wall particles inside their layers    | no  | yes
        freeSurface  | frozen (frozen outer layer) or none            | no  | frozen
        logInterval  | iterations between log lines                   | no  | 100
        sortInterval | iterations between cell-order sorts            | no  | 20
        maxParticles | refuse a lattice of more points than this      | no  | 5e7
    \endtable
    velocity and pressure as in sphSetParticles (see
    Foam::SPH::regionInitialConditions): velocity uniform, rotation,
    taylorGreen or expression (U "vector(...)" of x, y, z); pressure
    rotatingSquarePatch or expression (p "..." of x, y, z), checked when
    the dictionary is read.

    An entry that is not in this table (in the regions or the packing
    controls) is refused with a FatalIOError listing the valid ones, as is
    a region given as a word; a point inside two regions of the same type
    goes to the first in the dictionary (reported), so no two particles
    share a position.

SourceFiles
    particlePacking.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_particlePacking_H
#define SPH_particlePacking_H

#include "shape.H"
#include "regionInitialConditions.H"
#include "kernel.H"
#include "particleSet.H"
#include "cellList.H"
#include "PtrList.H"
#include "vectorField.H"
#include "Ostream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- Role of a particle during the packing
enum packingRole : std::uint8_t
{
    packFluid = 0,
    packWall = 1,
    packFrozen = 2
};


//- Statistics of a set of values
struct packingStatistics
{
    label n = 0;
    scalar mean = 0, std = 0, min = 0, max = 0;

    //- Largest abs(value - 1)
    scalar maxDeviation() const { return n ? Foam::max(max - 1, 1 - min) : 0; }
};


//- What the packing is measured by
struct packingMetrics
{
    packingStatistics fluid, interior, nearWall, nearFreeSurface, wall;
    scalar maxGradGammaH = 0;
    scalar minPairFluid = 0;
    scalar minPairAll = 0;
};


template<int D>
class particlePacking
{
public:

    typedef Vec<D> vec;


private:

    // Set-up

        const dictionary& dict_;
        const kernel& kernel_;
        const scalar dx_;
        const scalar h_;
        const scalar R_;
        const point origin_;

        //- Regions: shapes, fluid or wall, wall layers, dictionaries
        PtrList<shape> shapes_;
        List<word> regionNames_;
        boolList isFluid_;
        labelList layers_;
        List<const dictionary*> regionDicts_;

        //- Their initial velocity and pressure
        PtrList<regionInitialConditions> initialConditions_;


    // Controls

        label maxIter_;
        scalar tolGamma_;
        scalar tolGradGamma_;
        scalar CFL_;
        scalar damping_;
        scalar maxStep_;
        bool moveWalls_;
        bool frozenSurface_;
        label logInterval_;
        label sortInterval_;


    // Particles (extra fields: role, region, depth, clearance, moved, n)

        particleSet<D> ps_;
        cellList<D> cells_;
        std::vector<double> Gamma_;
        std::vector<vec> gradGamma_;
        label iterations_;


    // Lattice of generate()

        //- First index and number of points along each axis
        struct latticeBox
        {
            int lo[3] = {0, 0, 0};
            int n[3] = {1, 1, 1};
            label size = 1;
        };

        //- What each lattice point becomes
        struct latticeClasses
        {
            //- -1 none, 0 fluid, 1 wall, 2 frozen, 3 fluid-wall overlap
            std::vector<signed char> kind;
            //- The region it belongs to
            std::vector<label> owner;
            //- Depth below the wall surface, and the surface's normal
            std::vector<double> depth;
            std::vector<vector> normal;
        };


    // Private Member Functions

        point toPoint(const vec& x) const;
        vec toVec(const point& p) const;

        //- Rebuild the cell list (sorting the particles first if asked)
        void buildCells(const bool sort);

        //- Gamma and grad Gamma (one gathered pass) of the fluid and wall
        //  particles (all), or of those that move (fluid and mobile wall)
        void computeGamma(const bool all);

        //- Enforce the region constraints of particle i
        void constrain(const label i);


        // Steps of generate()

            //- FatalIOError for more lattice points than maxParticles
            void checkLatticeSize() const;

            //- The lattice over the regions' bounding box, widened by the
            //  support for the frozen layer
            latticeBox regionLattice() const;

            //- Position of lattice point idx
            point latticePoint(const latticeBox& lat, const label idx) const;

            //- The region whose frozen layer (within R of its surface)
            //  holds p, fluid regions first; -1 for none
            label frozenOwner(const point& p) const;

            //- Classify every lattice point (in parallel)
            void classifyLattice
            (
                const latticeBox& lat,
                latticeClasses& lc
            ) const;

            //- FatalIOError for fluid and wall regions that overlap
            void checkOverlaps
            (
                const latticeBox& lat,
                const latticeClasses& lc
            ) const;

            //- The particle set from the classified lattice
            void fillParticles
            (
                const latticeBox& lat,
                const latticeClasses& lc
            );

            //- Particles per region (FatalIOError for an empty one) and
            //  the lattice
            void reportRegions
            (
                const labelList& count,
                const label nFrozen,
                const label n
            ) const;


public:

    // Constructors

        //- From the sphPacking dictionary, the kernel, dx and the case
        //  directory (for relative surface files)
        particlePacking
        (
            const dictionary& dict,
            const kernel& k,
            const scalar dx,
            const fileName& caseDir
        );


    // Member Functions

        //- Estimated number of points of the lattice generate() allocates
        //  (the regions' bounding box widened by the support, over dx^D)
        double latticePoints() const;

        //- Estimated number of particles: the regions' bounding-box
        //  volumes over dx^D (an upper bound)
        double regionPoints() const;

        //- Fill the regions on the lattice (wall layers snapped, frozen
        //  layer added); FatalIOError for overlapping or empty regions,
        //  and, before anything is allocated, for more than maxParticles
        //  lattice points
        void generate();

        //- Move the wall particles onto their body-fitted layers (after
        //  generate(); before it the walls are the cut lattice)
        void snapWalls();

        //- Run the packing; returns the number of iterations
        label pack();

        //- Measure the current distribution
        packingMetrics metrics();

        //- Iterations done by pack()
        label iterations() const { return iterations_; }

        const particleSet<D>& particles() const { return ps_; }

        //- Role of particle i
        packingRole role(const label i) const;

        //- Region index of particle i
        label region(const label i) const;

        const List<word>& regionNames() const { return regionNames_; }

        //- The initial velocity and pressure of the regions
        const PtrList<regionInitialConditions>& initialConditions() const
        {
            return initialConditions_;
        }

        //- Positions as 3D points (z = origin z in 2D)
        vectorField positions() const;

        //- Last computed Gamma / grad Gamma (after metrics() or pack())
        const std::vector<double>& Gamma() const { return Gamma_; }
        const std::vector<vec>& gradGamma() const { return gradGamma_; }

        scalar dx() const { return dx_; }
        scalar h() const { return h_; }
        scalar supportRadius() const { return R_; }

        //- Write metrics as a log table
        static void printMetrics(Ostream& os, const word& stage, const packingMetrics& m);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
