// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "particlePacking.H"
#include "kernelDispatch.H"
#include "clockTime.H"
#include "setupChecks.H"
#include "labelPair.H"
#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Statistics of the values f[i] for the indices in set
Foam::SPH::packingStatistics stats
(
    const std::vector<double>& f,
    const std::vector<Foam::label>& set
)
{
    Foam::SPH::packingStatistics s;
    s.n = Foam::label(set.size());
    if (!s.n) return s;
    double sum = 0, sum2 = 0;
    s.min = std::numeric_limits<double>::max();
    s.max = -s.min;
    for (const Foam::label i : set)
    {
        sum += f[i];
        s.min = std::min(s.min, f[i]);
        s.max = std::max(s.max, f[i]);
    }
    s.mean = sum/s.n;
    for (const Foam::label i : set)
    {
        sum2 += (f[i] - s.mean)*(f[i] - s.mean);
    }
    s.std = std::sqrt(sum2/s.n);
    return s;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<int D>
Foam::point Foam::SPH::particlePacking<D>::toPoint(const vec& x) const
{
    point p(origin_);
    for (int d = 0; d < D; ++d) p[d] = x[d];
    return p;
}


template<int D>
typename Foam::SPH::particlePacking<D>::vec
Foam::SPH::particlePacking<D>::toVec(const point& p) const
{
    vec x;
    for (int d = 0; d < D; ++d) x[d] = p[d];
    return x;
}


template<int D>
void Foam::SPH::particlePacking<D>::buildCells(const bool sort)
{
    cells_.build(ps_.x, ps_.size(), R_);
    if (sort)
    {
        ps_.permute(cells_.order());
        cells_.markSorted();
    }
}


template<int D>
void Foam::SPH::particlePacking<D>::computeGamma(const bool all)
{
    const label n = ps_.size();
    Gamma_.resize(n);
    gradGamma_.resize(n);
    const std::vector<vec>& x = ps_.x;
    const std::vector<double>& V = ps_.m;   // rho = 1 while packing
    const std::vector<double>& role = ps_.scalarField("role");
    const std::vector<double>& mobile = ps_.scalarField("mobile");

    visitKernel<D>
    (
        kernel_, h_,
        [&](const auto& K)
        {
            #pragma omp parallel for schedule(static)
            for (label i = 0; i < n; ++i)
            {
                // Frozen particles are neighbours only; fixed wall
                // particles too while packing (all false)
                const packingRole r = packingRole(role[i]);
                if
                (
                    r == packFrozen
                 || (!all && r == packWall && !(moveWalls_ && mobile[i] > 0))
                )
                {
                    Gamma_[i] = 0;
                    gradGamma_[i] = vec::zero();
                    continue;
                }
                double G = K.W0()*V[i];
                vec gG = vec::zero();
                cells_.forNeighbours
                (
                    x[i], x,
                    [&](const label j, const vec& rij, const double r2)
                    {
                        if (j == i) return;
                        const double r = std::sqrt(r2);
                        G += K.W(r)*V[j];
                        gG += (K.F(r)*V[j])*rij;
                    }
                );
                Gamma_[i] = G;
                gradGamma_[i] = gG;
            }
        }
    );
}


template<int D>
void Foam::SPH::particlePacking<D>::constrain(const label i)
{
    std::vector<double>& role = ps_.scalarField("role");
    std::vector<double>& moved = ps_.scalarField("moved");
    std::vector<double>& clearance = ps_.scalarField("clearance");

    const packingRole r = packingRole(role[i]);
    if (r == packFrozen) return;
    if (moved[i] < clearance[i]) return;

    const shape& s = shapes_[label(ps_.scalarField("region")[i])];
    point p = toPoint(ps_.x[i]);
    vector n;
    const scalar d = s.distance(p, n);

    if (r == packFluid)
    {
        // Keep a fluid particle strictly inside its region
        const scalar eps = 1e-3*dx_;
        scalar di = d;
        if (d > -eps)
        {
            p -= (d + eps)*n;
            ps_.x[i] = toVec(p);
            const vec nv = toVec(n);
            const double un = dot(ps_.U[i], nv);
            if (un > 0) ps_.U[i] -= un*nv;
            di = -eps;
        }
        clearance[i] = -di;
    }
    else
    {
        // Back onto the layer surface of a wall particle
        const scalar depth = ps_.scalarField("depth")[i];
        p -= (d + depth)*n;
        ps_.x[i] = toVec(p);
        ps_.vectorField("n")[i] = toVec(n);
        clearance[i] = 0.02*dx_;
    }
    moved[i] = 0;
}


template<int D>
void Foam::SPH::particlePacking<D>::checkLatticeSize() const
{
    // The lattice below is allocated in full: refuse a count that would
    // exhaust the memory (or overflow a label) before allocating
    const double nLattice = latticePoints();
    const double limit = setupChecks::maxParticles(dict_);
    if (!(nLattice <= limit) || !(nLattice < double(labelMax)))
    {
        FatalIOErrorInFunction(dict_)
            << "The lattice over the regions (dx = " << dx_ << ") has about "
            << nLattice << " points, more than maxParticles = " << limit
            << " of " << dict_.name() << ": give a larger dx"
            << exit(FatalIOError);
    }
}


template<int D>
typename Foam::SPH::particlePacking<D>::latticeBox
Foam::SPH::particlePacking<D>::regionLattice() const
{
    // Lattice over the regions, widened by the support for the frozen layer
    boundBox bb(boundBox::invertedBox);
    forAll(shapes_, ri)
    {
        bb.add(shapes_[ri].bounds());
    }
    latticeBox lat;
    for (int d = 0; d < D; ++d)
    {
        lat.lo[d] = int(std::floor((bb.min()[d] - R_ - origin_[d])/dx_)) - 1;
        const int hi =
            int(std::ceil((bb.max()[d] + R_ - origin_[d])/dx_)) + 1;
        lat.n[d] = hi - lat.lo[d] + 1;
        lat.size *= lat.n[d];
    }
    return lat;
}


template<int D>
Foam::point Foam::SPH::particlePacking<D>::latticePoint
(
    const latticeBox& lat,
    const label idx
) const
{
    label rem = idx;
    point p(origin_);
    for (int d = 0; d < D; ++d)
    {
        const label id = rem % lat.n[d];
        rem /= lat.n[d];
        p[d] = origin_[d] + (lat.lo[d] + id + 0.5)*dx_;
    }
    return p;
}


template<int D>
Foam::label Foam::SPH::particlePacking<D>::frozenOwner(const point& p) const
{
    // Fluid regions first: a frozen particle owned by a fluid region marks
    // a free surface
    for (label pass = 0; pass < 2; ++pass)
    {
        forAll(shapes_, ri)
        {
            if (isFluid_[ri] != (pass == 0)) continue;
            const boundBox& sb = shapes_[ri].bounds();
            bool near = true;
            for (int d = 0; d < D; ++d)
            {
                near = near
                    && p[d] > sb.min()[d] - R_ && p[d] < sb.max()[d] + R_;
            }
            if (near && shapes_[ri].distance(p) < R_)
            {
                return ri;
            }
        }
    }
    return -1;
}


template<int D>
void Foam::SPH::particlePacking<D>::classifyLattice
(
    const latticeBox& lat,
    latticeClasses& lc
) const
{
    const label total = lat.size;
    lc.kind.assign(total, -1);
    lc.owner.assign(total, -1);
    lc.depth.assign(total, 0);
    lc.normal.assign(total, vector::zero);

    // Points inside two regions of the same type: they go to the first
    // (one particle, never two at the same position); counted and reported
    label nSameType = 0;
    labelPair sameTypePair(-1, -1);
    label sameTypeFirst = -1;

    #pragma omp parallel for schedule(dynamic, 512) reduction(+:nSameType)
    for (label idx = 0; idx < total; ++idx)
    {
        const point p(latticePoint(lat, idx));

        label fluidOwner = -1, wallOwner = -1;
        forAll(shapes_, ri)
        {
            const boundBox& sb = shapes_[ri].bounds();
            bool inBox = true;
            for (int d = 0; d < D; ++d)
            {
                inBox = inBox && p[d] >= sb.min()[d] && p[d] <= sb.max()[d];
            }
            if (!inBox || !shapes_[ri].inside(p)) continue;
            label& o = isFluid_[ri] ? fluidOwner : wallOwner;
            if (o >= 0)
            {
                ++nSameType;
                // The first such point in lattice order (deterministic)
                #pragma omp critical(sphPackingSameType)
                if (sameTypeFirst < 0 || idx < sameTypeFirst)
                {
                    sameTypeFirst = idx;
                    sameTypePair = labelPair(o, ri);
                }
                continue;
            }
            o = ri;
        }

        if (fluidOwner >= 0 && wallOwner >= 0)
        {
            lc.kind[idx] = 3;
            lc.owner[idx] = fluidOwner;
        }
        else if (fluidOwner >= 0)
        {
            lc.kind[idx] = 0;
            lc.owner[idx] = fluidOwner;
        }
        else if (wallOwner >= 0)
        {
            vector n;
            const scalar dep = -shapes_[wallOwner].distance(p, n);
            if (dep < layers_[wallOwner]*dx_ + R_)
            {
                // Wall layers, and frozen layers below them (so that a
                // wall particle sees a full kernel too)
                lc.kind[idx] = dep < layers_[wallOwner]*dx_ ? 1 : 2;
                lc.owner[idx] = wallOwner;
                lc.depth[idx] = dep;
                lc.normal[idx] = n;
            }
        }
        else if (frozenSurface_)
        {
            const label ri = frozenOwner(p);
            if (ri >= 0)
            {
                lc.kind[idx] = 2;
                lc.owner[idx] = ri;
            }
        }
    }

    if (nSameType)
    {
        Info<< "Regions of the same type overlap (e.g. "
            << regionNames_[sameTypePair.first()] << " and "
            << regionNames_[sameTypePair.second()] << "): " << nSameType
            << " lattice points lie inside more than one; each goes to the"
            << " first of its regions in the dictionary (one particle per"
            << " point)" << endl;
    }
}


template<int D>
void Foam::SPH::particlePacking<D>::checkOverlaps
(
    const latticeBox& lat,
    const latticeClasses& lc
) const
{
    // Overlapping fluid and wall regions: the first point reports them all
    for (label idx = 0; idx < lat.size; ++idx)
    {
        if (lc.kind[idx] != 3) continue;
        const point p(latticePoint(lat, idx));
        label w = -1;
        forAll(shapes_, ri)
        {
            if (!isFluid_[ri] && shapes_[ri].inside(p))
            {
                w = ri;
                break;
            }
        }
        label nOverlap = 0;
        for (const signed char k : lc.kind) nOverlap += (k == 3);
        FatalIOErrorInFunction(*regionDicts_[lc.owner[idx]])
            << "Fluid region " << regionNames_[lc.owner[idx]]
            << " overlaps wall region " << (w >= 0 ? regionNames_[w] : word("?"))
            << ": " << nOverlap << " lattice points lie inside both, e.g. "
            << p << nl
            << "Cut the wall out of the fluid (a 'difference' shape)"
            << exit(FatalIOError);
    }
}


template<int D>
void Foam::SPH::particlePacking<D>::fillParticles
(
    const latticeBox& lat,
    const latticeClasses& lc
)
{
    label n = 0;
    for (const signed char k : lc.kind) n += (k >= 0);
    ps_ = particleSet<D>();
    ps_.resize(n);
    ps_.nOwned = n;
    // The packing's fields, registered once (looked up by name after)
    std::vector<double>& role = ps_.addScalar("role");
    std::vector<double>& region = ps_.addScalar("region");
    std::vector<double>& dep = ps_.addScalar("depth");
    std::vector<double>& clearance = ps_.addScalar("clearance");
    std::vector<double>& moved = ps_.addScalar("moved");
    std::vector<vec>& nrm = ps_.addVector("n");
    std::vector<double>& snap = ps_.addScalar("snap");
    ps_.addScalar("mobile");

    labelList count(shapes_.size(), Zero);
    label nFrozen = 0;
    const scalar V = std::pow(dx_, D);
    label k = 0;
    for (label idx = 0; idx < lat.size; ++idx)
    {
        const signed char kind = lc.kind[idx];
        if (kind < 0) continue;
        const label owner = lc.owner[idx];
        ps_.x[k] = toVec(latticePoint(lat, idx));
        ps_.m[k] = V;
        ps_.rho[k] = 1;
        ps_.type[k] = (kind == 0 ? fluidParticle : wallParticle);
        ps_.id[k] = k;
        role[k] = kind;
        region[k] = owner;
        clearance[k] = 0;
        moved[k] = 0;
        if (kind == 1 || (kind == 2 && !isFluid_[owner]))
        {
            // Body-fitted layer: depth (floor(delta/dx) + 1/2) dx
            const scalar target = (std::floor(lc.depth[idx]/dx_) + 0.5)*dx_;
            dep[k] = target;
            snap[k] = lc.depth[idx] - target;
            nrm[k] = toVec(lc.normal[idx]);
        }
        if (kind == 2)
        {
            ++nFrozen;
        }
        else
        {
            ++count[owner];
        }
        ++k;
    }

    reportRegions(count, nFrozen, n);
}


template<int D>
void Foam::SPH::particlePacking<D>::reportRegions
(
    const labelList& count,
    const label nFrozen,
    const label n
) const
{
    forAll(shapes_, ri)
    {
        if (count[ri] == 0)
        {
            FatalIOErrorInFunction(*regionDicts_[ri])
                << "Region " << regionNames_[ri] << " holds no particle: its"
                << " shape contains no lattice point"
                << (isFluid_[ri] ? "" : " within its wall layers")
                << " (dx = " << dx_ << ", origin " << origin_ << ")"
                << exit(FatalIOError);
        }
        Info<< "Region " << regionNames_[ri] << ": " << count[ri] << " "
            << (isFluid_[ri] ? "fluid" : "wall") << " particles";
        if (!isFluid_[ri]) Info<< " (" << layers_[ri] << " layers)";
        Info<< endl;
    }
    Info<< "Frozen particles (fixed, counted in Gamma, not written): "
        << nFrozen << (frozenSurface_ ? " below the wall layers and beyond"
        " the regions' surfaces" : " below the wall layers") << endl;
    Info<< "Lattice: dx = " << dx_ << ", h = " << h_ << ", support R = " << R_
        << ", " << n << " particles" << nl << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<int D>
Foam::SPH::particlePacking<D>::particlePacking
(
    const dictionary& dict,
    const kernel& k,
    const scalar dx,
    const fileName& caseDir
)
:
    dict_(dict),
    kernel_(k),
    dx_(dx),
    h_(k.hdx()*dx),
    R_(k.support(h_)),
    origin_(dict.getOrDefault<point>("origin", Zero)),
    iterations_(0)
{
    const dictionary& regionsDict = setupChecks::subDict(dict, "regions");
    // A region given as a word or a value is refused, not skipped
    setupChecks::allSubDicts(regionsDict, "region");
    const label defaultLayers = label(std::ceil(R_/dx_ - 1e-9));
    bool anyFluid = false;
    for (const entry& e : regionsDict)
    {
        const dictionary& rd = e.dict();
        setupChecks::checkEntries
        (
            rd, {"type", "shape", "layers", "velocity", "pressure"},
            "region " + e.keyword()
        );
        const word type(rd.get<word>("type"));
        if (type != "fluid" && type != "wall")
        {
            FatalIOErrorInFunction(rd)
                << "Entry 'type' of region " << e.keyword()
                << " must be fluid or wall, found " << type
                << exit(FatalIOError);
        }
        const label nl = rd.getOrDefault<label>("layers", defaultLayers);
        if (nl < 1)
        {
            FatalIOErrorInFunction(rd)
                << "Entry 'layers' of region " << e.keyword()
                << " must be at least 1, found " << nl << exit(FatalIOError);
        }
        const dictionary& shapeDict = setupChecks::subDict(rd, "shape");
        regionNames_.append(e.keyword());
        isFluid_.append(type == "fluid");
        anyFluid = anyFluid || type == "fluid";
        layers_.append(nl);
        regionDicts_.append(&rd);
        shapes_.append
        (
            shape::New(e.keyword(), shapeDict, D, caseDir).ptr()
        );
        // Initial velocity and pressure: checked (expressions parsed) now,
        // before any particle is made
        initialConditions_.append
        (
            new regionInitialConditions(rd, e.keyword(), type == "fluid")
        );
    }
    if (regionNames_.empty())
    {
        FatalIOErrorInFunction(regionsDict)
            << "No regions given" << exit(FatalIOError);
    }
    if (!anyFluid)
    {
        FatalIOErrorInFunction(regionsDict)
            << "No fluid region: at least one region must be 'type fluid'"
            << exit(FatalIOError);
    }

    const dictionary* pdPtr = setupChecks::optionalSubDict(dict, "packing");
    const dictionary& pd = pdPtr ? *pdPtr : dictionary::null;
    setupChecks::checkEntries
    (
        pd,
        {
            "maxIter", "tolGamma", "tolGradGamma", "CFL", "damping",
            "maxStep", "moveWalls", "freeSurface", "logInterval",
            "sortInterval"
        },
        "the packing controls"
    );
    maxIter_ = pd.getOrDefault<label>("maxIter", 3000);
    tolGamma_ = pd.getOrDefault<scalar>("tolGamma", 0.005);
    tolGradGamma_ = pd.getOrDefault<scalar>("tolGradGamma", 0.001);
    CFL_ = pd.getOrDefault<scalar>("CFL", 0.2);
    damping_ = pd.getOrDefault<scalar>("damping", 1);
    maxStep_ = pd.getOrDefault<scalar>("maxStep", 0.1);
    moveWalls_ = pd.getOrDefault<bool>("moveWalls", true);
    logInterval_ = max(pd.getOrDefault<label>("logInterval", 100), 1);
    sortInterval_ = max(pd.getOrDefault<label>("sortInterval", 20), 1);
    const word fs(pd.getOrDefault<word>("freeSurface", "frozen"));
    if (fs != "frozen" && fs != "none")
    {
        FatalIOErrorInFunction(pd)
            << "Entry 'freeSurface' must be frozen or none, found " << fs
            << exit(FatalIOError);
    }
    frozenSurface_ = (fs == "frozen");
    if (!(CFL_ > 0) || !(maxStep_ > 0) || damping_ < 0 || maxIter_ < 0)
    {
        FatalIOErrorInFunction(pd)
            << "Entries 'CFL' and 'maxStep' must be positive, 'damping' and"
            << " 'maxIter' not negative" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<int D>
double Foam::SPH::particlePacking<D>::latticePoints() const
{
    boundBox bb(boundBox::invertedBox);
    forAll(shapes_, ri)
    {
        bb.add(shapes_[ri].bounds());
    }
    double n = 1;
    for (int d = 0; d < D; ++d)
    {
        n *= (bb.max()[d] - bb.min()[d] + 2*R_)/dx_ + 3;
    }
    return n;
}


template<int D>
double Foam::SPH::particlePacking<D>::regionPoints() const
{
    double n = 0;
    forAll(shapes_, ri)
    {
        const boundBox sb(shapes_[ri].bounds());
        double nr = 1;
        for (int d = 0; d < D; ++d)
        {
            nr *= (sb.max()[d] - sb.min()[d])/dx_ + 1;
        }
        n += nr;
    }
    return n;
}


template<int D>
void Foam::SPH::particlePacking<D>::generate()
{
    // The lattice is allocated in full: its size is checked first
    checkLatticeSize();
    const latticeBox lat(regionLattice());

    latticeClasses lc;
    classifyLattice(lat, lc);
    checkOverlaps(lat, lc);
    fillParticles(lat, lc);
}


template<int D>
void Foam::SPH::particlePacking<D>::snapWalls()
{
    std::vector<double>& role = ps_.scalarField("role");
    std::vector<double>& snap = ps_.scalarField("snap");
    std::vector<double>& mobile = ps_.scalarField("mobile");
    const std::vector<vec>& nrm = ps_.vectorField("n");
    label nMoved = 0;
    scalar maxMove = 0;
    for (label i = 0; i < ps_.size(); ++i)
    {
        if (packingRole(role[i]) == packFluid) continue;
        // A wall particle already on its layer (flat walls on the lattice)
        // stays; one that was moved packs inside its layer
        mobile[i] = std::abs(snap[i]) > 1e-9*dx_;
        ps_.x[i] += snap[i]*nrm[i];
        if (std::abs(snap[i]) > 1e-9*dx_)
        {
            // Two lattice points on one normal line land on the same layer
            // point, where their pair force vanishes: a small tangential
            // offset (deterministic, from the particle id) lets the packing
            // separate them
            vec t;
            if (D == 2)
            {
                t[0] = -nrm[i][1];
                t[1 % D] = nrm[i][0];
            }
            else
            {
                vec e = vec::zero();
                e[std::abs(nrm[i][0]) < 0.9 ? 0 : 1] = 1;
                t = e - dot(e, nrm[i])*nrm[i];
                t *= 1.0/mag(t);
            }
            const double u =
                double((ps_.id[i]*2654435761u) % 1000u)/1000.0 - 0.5;
            ps_.x[i] += (0.02*dx_*u)*t;
        }
        nMoved += (std::abs(snap[i]) > 1e-9*dx_);
        maxMove = std::max(maxMove, std::abs(snap[i]));
        snap[i] = 0;
    }
    Info<< "Wall particles moved onto their layers (dx/2, 3dx/2, ... deep): "
        << nMoved << ", by up to " << maxMove/dx_ << " dx" << endl;
}


template<int D>
Foam::label Foam::SPH::particlePacking<D>::pack()
{
    const label n = ps_.size();
    const scalar dt = CFL_*h_;
    const scalar beta = damping_/h_;
    const scalar uMax = maxStep_*dx_/dt;
    const scalar relax = 1.0/(1.0 + beta*dt);

    Info<< "Packing (Colagrossi et al. 2012): dt = " << CFL_ << " h, beta = "
        << damping_ << "/h, maxIter " << maxIter_ << ", stop at max|Gamma - 1| < "
        << tolGamma_ << " and max|grad Gamma| h < " << tolGradGamma_
        << (moveWalls_ ? "; wall particles move inside their layers" : "")
        << nl << endl;

    clockTime clock;
    label it = 0;
    for (;; ++it)
    {
        buildCells(it % sortInterval_ == 0);
        computeGamma(false);

        const std::vector<double>& role = ps_.scalarField("role");
        double maxDev = 0, maxG = 0, Ek = 0;
        label nF = 0;
        #pragma omp parallel for reduction(max:maxDev, maxG) reduction(+:Ek, nF)
        for (label i = 0; i < n; ++i)
        {
            if (packingRole(role[i]) != packFluid) continue;
            maxDev = std::max(maxDev, std::abs(Gamma_[i] - 1));
            maxG = std::max(maxG, mag(gradGamma_[i])*h_);
            Ek += 0.5*magSqr(ps_.U[i]);
            ++nF;
        }
        const bool converged = maxDev < tolGamma_ && maxG < tolGradGamma_;

        if (it % logInterval_ == 0 || converged || it == maxIter_)
        {
            Info<< "Iteration " << it << "  max|Gamma - 1| " << maxDev
                << "  max|grad Gamma| h " << maxG
                << "  rms U " << std::sqrt(2*Ek/max(nF, 1))
                << "  ExecutionTime = " << clock.elapsedTime() << " s" << endl;
        }
        if (converged)
        {
            Info<< nl << "Converged in " << it << " iterations" << endl;
            break;
        }
        if (it == maxIter_)
        {
            Info<< nl << "Stopped at the iteration limit " << maxIter_
                << " (not converged)" << endl;
            break;
        }

        // Damped pseudo-dynamics
        std::vector<double>& moved = ps_.scalarField("moved");
        const std::vector<double>& mobile = ps_.scalarField("mobile");
        const std::vector<vec>& nrm = ps_.vectorField("n");
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            const packingRole r = packingRole(role[i]);
            if
            (
                r == packFrozen
             || (r == packWall && !(moveWalls_ && mobile[i] > 0))
            )
            {
                continue;
            }
            vec a = -gradGamma_[i];
            vec u = (ps_.U[i] + dt*a)*relax;
            if (r == packWall)
            {
                u -= dot(u, nrm[i])*nrm[i];
            }
            const double um = mag(u);
            if (um > uMax) u *= uMax/um;
            ps_.U[i] = u;
            ps_.x[i] += dt*u;
            moved[i] += dt*std::min(um, double(uMax));
        }

        #pragma omp parallel for schedule(dynamic, 256)
        for (label i = 0; i < n; ++i)
        {
            constrain(i);
        }
    }
    iterations_ = it;
    Info<< "Packing time " << clock.elapsedTime() << " s" << nl << endl;
    return it;
}


template<int D>
Foam::SPH::packingMetrics Foam::SPH::particlePacking<D>::metrics()
{
    buildCells(false);
    computeGamma(true);

    const label n = ps_.size();
    const std::vector<double>& role = ps_.scalarField("role");
    const std::vector<double>& region = ps_.scalarField("region");
    const std::vector<vec>& x = ps_.x;
    const scalar R2 = R_*R_;

    std::vector<signed char> nearWall(n, 0), nearFrozen(n, 0);
    std::vector<double> minFluid(n, GREAT), minAll(n, GREAT);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        const packingRole ri = packingRole(role[i]);
        if (ri == packFrozen) continue;
        cells_.forCandidates
        (
            x[i],
            [&](const label j)
            {
                if (j == i) return;
                const double r2 = magSqr(x[i] - x[j]);
                if (r2 >= R2) return;
                const packingRole rj = packingRole(role[j]);
                if (rj == packFrozen)
                {
                    if (isFluid_[label(region[j])]) nearFrozen[i] = 1;
                    return;
                }
                if (rj == packWall) nearWall[i] = 1;
                const double r = std::sqrt(r2);
                minAll[i] = std::min(minAll[i], r);
                if (ri == packFluid || rj == packFluid)
                {
                    minFluid[i] = std::min(minFluid[i], r);
                }
            }
        );
    }

    std::vector<label> fluid, interior, wall, nw, nfs;
    packingMetrics m;
    m.minPairAll = GREAT;
    m.minPairFluid = GREAT;
    for (label i = 0; i < n; ++i)
    {
        const packingRole ri = packingRole(role[i]);
        if (ri == packFrozen) continue;
        m.minPairAll = min(m.minPairAll, minAll[i]);
        m.minPairFluid = min(m.minPairFluid, minFluid[i]);
        if (ri == packWall)
        {
            wall.push_back(i);
            continue;
        }
        fluid.push_back(i);
        m.maxGradGammaH = max(m.maxGradGammaH, mag(gradGamma_[i])*h_);
        if (nearWall[i]) nw.push_back(i);
        if (nearFrozen[i]) nfs.push_back(i);
        if (!nearWall[i] && !nearFrozen[i]) interior.push_back(i);
    }
    m.minPairAll /= dx_;
    m.minPairFluid /= dx_;
    m.fluid = stats(Gamma_, fluid);
    m.interior = stats(Gamma_, interior);
    m.nearWall = stats(Gamma_, nw);
    m.nearFreeSurface = stats(Gamma_, nfs);
    m.wall = stats(Gamma_, wall);
    return m;
}


template<int D>
Foam::SPH::packingRole Foam::SPH::particlePacking<D>::role(const label i) const
{
    return packingRole(ps_.scalarField("role")[i]);
}


template<int D>
Foam::label Foam::SPH::particlePacking<D>::region(const label i) const
{
    return label(ps_.scalarField("region")[i]);
}


template<int D>
Foam::vectorField Foam::SPH::particlePacking<D>::positions() const
{
    vectorField p(ps_.size());
    forAll(p, i)
    {
        p[i] = toPoint(ps_.x[i]);
    }
    return p;
}


template<int D>
void Foam::SPH::particlePacking<D>::printMetrics
(
    Ostream& os,
    const word& stage,
    const packingMetrics& m
)
{
    auto row = [&](const char* name, const packingStatistics& s)
    {
        os  << "    " << word(name) << token::TAB << s.n << token::TAB
            << s.mean << token::TAB << s.std << token::TAB << s.min
            << token::TAB << s.max << nl;
    };
    os  << "Metrics (" << stage << "): Gamma = sum_j W_ij V_j" << nl
        << "    set" << token::TAB << "n" << token::TAB << "mean" << token::TAB
        << "std" << token::TAB << "min" << token::TAB << "max" << nl;
    row("fluid", m.fluid);
    row("interior", m.interior);
    row("nearWall", m.nearWall);
    row("nearFreeSurface", m.nearFreeSurface);
    row("wall", m.wall);
    os  << "    max|grad Gamma| h (fluid)      " << m.maxGradGammaH << nl
        << "    min pair distance/dx (fluid)   " << m.minPairFluid << nl
        << "    min pair distance/dx (all)     " << m.minPairAll << nl << endl;
}


// * * * * * * * * * * * * * Explicit Instantiations * * * * * * * * * * * * //

template class Foam::SPH::particlePacking<2>;
template class Foam::SPH::particlePacking<3>;


// ************************************************************************* //
