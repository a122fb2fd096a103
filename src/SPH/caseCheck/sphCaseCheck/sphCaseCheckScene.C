// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "sphCaseCheck.H"
#include "cellList.H"
#include <cmath>
#include <queue>
#include <vector>
#include <algorithm>
#include <cstdint>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- Voxels of the domain: 0 empty, 1 fluid, 2 wall
template<int D>
class voxels
{
public:

    int n[D];
    double lo[D];
    double c[D];
    bool per[D];
    label size;
    std::vector<std::uint8_t> state;

    voxels
    (
        const boundBox& bb,
        const FixedList<bool, 3>& periodic,
        const double dx,
        const label maxCells
    )
    {
        double side = dx;
        for (int pass = 0; pass < 200; ++pass)
        {
            double total = 1;
            for (int d = 0; d < D; ++d)
            {
                total *= std::max(1.0, std::floor(bb.span()[d]/side));
            }
            if (total <= maxCells) break;
            side *= 1.1;
        }
        size = 1;
        for (int d = 0; d < D; ++d)
        {
            n[d] = std::max(1, int(std::floor(bb.span()[d]/side)));
            c[d] = bb.span()[d]/n[d];
            lo[d] = bb.min()[d];
            per[d] = periodic[d];
            size *= n[d];
        }
        state.assign(size, 0);
    }

    double maxSide() const
    {
        double m = 0;
        for (int d = 0; d < D; ++d) m = std::max(m, c[d]);
        return m;
    }

    label index(const int* ijk) const
    {
        label k = 0;
        for (int d = D - 1; d >= 0; --d) k = k*n[d] + ijk[d];
        return k;
    }

    void coords(label k, int* ijk) const
    {
        for (int d = 0; d < D; ++d)
        {
            ijk[d] = int(k % n[d]);
            k /= n[d];
        }
    }

    point centre(const label k) const
    {
        int ijk[D];
        coords(k, ijk);
        point p(Zero);
        for (int d = 0; d < D; ++d) p[d] = lo[d] + (ijk[d] + 0.5)*c[d];
        return p;
    }

    //- Cell of a point; false when outside (in a non-periodic direction)
    bool cellOf(const point& p, int* ijk) const
    {
        for (int d = 0; d < D; ++d)
        {
            int i = int(std::floor((p[d] - lo[d])/c[d]));
            if (per[d])
            {
                i = ((i % n[d]) + n[d]) % n[d];
            }
            else if (i < 0 || i >= n[d])
            {
                return false;
            }
            ijk[d] = i;
        }
        return true;
    }

    //- On a face of the domain that is not periodic
    bool onOpenFace(const label k) const
    {
        int ijk[D];
        coords(k, ijk);
        for (int d = 0; d < D; ++d)
        {
            if (!per[d] && (ijk[d] == 0 || ijk[d] == n[d] - 1)) return true;
        }
        return false;
    }

    //- f(nb) for the face neighbours of cell k (periodic wrap)
    template<class F>
    void forFaceNeighbours(const label k, F&& f) const
    {
        int ijk[D];
        coords(k, ijk);
        for (int d = 0; d < D; ++d)
        {
            for (int s = -1; s <= 1; s += 2)
            {
                int q[D];
                for (int e = 0; e < D; ++e) q[e] = ijk[e];
                q[d] += s;
                if (q[d] < 0 || q[d] >= n[d])
                {
                    if (!per[d] || n[d] < 3) continue;
                    q[d] = (q[d] + n[d]) % n[d];
                }
                f(index(q));
            }
        }
    }

    //- f(k, distance) for the cells whose centre lies within r of p
    //  (periodic wrap; the distance to the nearest image)
    template<class F>
    void forCellsNear(const point& p, const double r, F&& f) const
    {
        int lo_[D], hi_[D];
        for (int d = 0; d < D; ++d)
        {
            lo_[d] = int(std::floor((p[d] - r - lo[d])/c[d] - 0.5)) + 1;
            hi_[d] = int(std::floor((p[d] + r - lo[d])/c[d] - 0.5));
            if (!per[d])
            {
                lo_[d] = std::max(lo_[d], 0);
                hi_[d] = std::min(hi_[d], n[d] - 1);
            }
        }
        int q[D];
        for (int d = 0; d < D; ++d) q[d] = lo_[d];
        if (D > 0)
        {
            for (int d = 0; d < D; ++d) if (lo_[d] > hi_[d]) return;
        }
        while (true)
        {
            double r2 = 0;
            int w[D];
            for (int d = 0; d < D; ++d)
            {
                const double x = lo[d] + (q[d] + 0.5)*c[d] - p[d];
                r2 += x*x;
                w[d] = per[d] ? ((q[d] % n[d]) + n[d]) % n[d] : q[d];
            }
            if (r2 < r*r) f(index(w), std::sqrt(r2));
            int d = 0;
            while (d < D && ++q[d] > hi_[d])
            {
                q[d] = lo_[d];
                ++d;
            }
            if (d == D) break;
        }
    }
};


//- Height of a cell's centre along up, computed where it is read (an array
//  of them would be the largest of the check's per-cell arrays)
template<int D>
struct cellHeights
{
    const voxels<D>& vox;
    const vector up;

    double operator[](const label k) const { return vox.centre(k) & up; }
};

typedef SPH::sphCaseCheck::sceneData sceneData;


//- Mark the voxels within rMark of a particle: walls first, then fluid
//  where no wall is
template<int D>
void markVoxels
(
    voxels<D>& vox,
    const vectorField& x,
    const labelField& type,
    const double rMark
)
{
    for (int pass = 0; pass < 2; ++pass)
    {
        const label want = pass == 0 ? 1 : 0;
        const std::uint8_t value = pass == 0 ? 2 : 1;
        forAll(x, i)
        {
            if (type[i] != want) continue;
            vox.forCellsNear
            (
                x[i], rMark,
                [&](const label k, const double)
                {
                    if (vox.state[k] == 0) vox.state[k] = value;
                }
            );
        }
    }
}


//- The fluid's top, bottom and depth along up
void fluidHeights
(
    sceneData& sd,
    const vectorField& x,
    const labelField& type,
    const vector& up,
    const double dx
)
{
    sd.sTop = -GREAT;
    sd.sBottom = GREAT;
    label nf = 0;
    forAll(x, i)
    {
        if (type[i] != 0) continue;
        ++nf;
        sd.sTop = std::max(sd.sTop, double(x[i] & up));
        sd.sBottom = std::min(sd.sBottom, double(x[i] & up));
    }
    if (!nf) sd.sTop = sd.sBottom = 0;
    sd.H = sd.gravity ? sd.sTop - sd.sBottom + dx : 0;
}


//- The rim: the least highest point of a path through non-wall cells
//  from the fluid to an open face (a minimax path, Dijkstra's order)
template<int D>
void findRim
(
    sceneData& sd,
    const voxels<D>& vox,
    const cellHeights<D>& s
)
{
    typedef std::pair<double, label> item;
    std::priority_queue<item, std::vector<item>, std::greater<item>> q;
    std::vector<double> key(vox.size, GREAT);
    std::vector<label> saddle(vox.size, -1);
    for (label k = 0; k < vox.size; ++k)
    {
        if (vox.state[k] == 1)
        {
            key[k] = s[k];
            saddle[k] = k;
            q.push(item(s[k], k));
        }
    }
    sd.enclosed = true;
    while (!q.empty())
    {
        const item it = q.top();
        q.pop();
        const label k = it.second;
        if (it.first > key[k]) continue;
        if (vox.onOpenFace(k))
        {
            sd.enclosed = false;
            sd.sRim = it.first;
            sd.rimAt = vox.centre(saddle[k]);
            break;
        }
        vox.forFaceNeighbours
        (
            k,
            [&](const label nb)
            {
                if (vox.state[nb] == 2) return;
                const double kn = std::max(it.first, s[nb]);
                if (kn < key[nb])
                {
                    key[nb] = kn;
                    saddle[nb] = s[nb] > it.first ? nb : saddle[k];
                    q.push(item(kn, nb));
                }
            }
        );
    }
}


//- The basin: the cells the fluid reaches without passing the rim
template<int D>
std::vector<std::uint8_t> findBasin
(
    const sceneData& sd,
    const voxels<D>& vox,
    const cellHeights<D>& s
)
{
    std::vector<std::uint8_t> basin(vox.size, 0);
    const double limit =
        (!sd.gravity || sd.enclosed) ? GREAT : sd.sRim - 0.5*sd.cell;
    std::vector<label> front;
    for (label k = 0; k < vox.size; ++k)
    {
        if (vox.state[k] == 1)
        {
            basin[k] = 1;
            front.push_back(k);
        }
    }
    while (!front.empty())
    {
        const label k = front.back();
        front.pop_back();
        vox.forFaceNeighbours
        (
            k,
            [&](const label nb)
            {
                if (basin[nb] || vox.state[nb] == 2 || s[nb] > limit)
                {
                    return;
                }
                basin[nb] = 1;
                front.push_back(nb);
            }
        );
    }
    return basin;
}


//- Free surface: empty space next to the fluid, or fluid on an open face
//  of the domain.  Returns the number of fluid cells
template<int D>
label findFreeSurface(sceneData& sd, const voxels<D>& vox)
{
    label nFluidCells = 0;
    for (label k = 0; k < vox.size; ++k)
    {
        if (vox.state[k] == 1)
        {
            ++nFluidCells;
            if (vox.onOpenFace(k)) sd.freeSurface = true;
        }
        else if (vox.state[k] == 0 && !sd.freeSurface)
        {
            vox.forFaceNeighbours
            (
                k,
                [&](const label nb)
                {
                    if (vox.state[nb] == 1) sd.freeSurface = true;
                }
            );
        }
    }
    return nFluidCells;
}


//- The lowest point of the basin, and its empty space below the fluid's
//  top (into which the fluid will spread)
template<int D>
void findSpreading
(
    sceneData& sd,
    const voxels<D>& vox,
    const cellHeights<D>& s,
    const std::vector<std::uint8_t>& basin,
    const label nFluidCells
)
{
    sd.sLow = sd.sBottom;
    for (label k = 0; k < vox.size; ++k)
    {
        if (!basin[k]) continue;
        sd.sLow = std::min(sd.sLow, s[k]);
        if (vox.state[k] == 0 && sd.gravity && s[k] < sd.sTop - sd.cell)
        {
            ++sd.nEmptyBelowTop;
        }
    }
    sd.spreads =
        sd.gravity
     && sd.nEmptyBelowTop >= std::max(label(10), nFluidCells/50);
}


//- Distance from the fluid to an open face (for scenes without gravity)
template<int D>
void findOpenDistance
(
    sceneData& sd,
    const vectorField& x,
    const labelField& type,
    const boundBox& domain,
    const FixedList<bool, 3>& periodic
)
{
    forAll(x, i)
    {
        if (type[i] != 0) continue;
        for (int d = 0; d < D; ++d)
        {
            if (periodic[d]) continue;
            sd.openDistance = std::min
            (
                sd.openDistance,
                std::min
                (
                    x[i][d] - domain.min()[d],
                    domain.max()[d] - x[i][d]
                )
            );
        }
    }
}


//- Wall layers: for each wall particle with the fluid's cells in front of
//  it, the number of wall particles behind it along the normal
template<int D>
void countWallLayers
(
    sceneData& sd,
    const voxels<D>& vox,
    const std::vector<std::uint8_t>& basin,
    const vectorField& x,
    const labelField& type,
    const double dx,
    const double R,
    const label layersNeeded
)
{
    typedef SPH::Vec<D> vec;

    std::vector<vec> w;
    forAll(x, i)
    {
        if (type[i] != 1) continue;
        vec v;
        for (int d = 0; d < D; ++d) v[d] = x[i][d];
        w.push_back(v);
    }
    if (w.empty()) return;

    SPH::cellList<D> cl;
    cl.build(w, label(w.size()), R);
    // A wall particle within 0.85 dx of a point: 0 or >= dx on a lattice,
    // and no gaps along curved body-fitted layers (sphPacking)
    const double tol2 = 0.7225*dx*dx;

    auto wallNear = [&](const vec& p, const label self)
    {
        bool found = false;
        cl.forNeighbours
        (
            p, w,
            [&](const label j, const vec&, const double r2)
            {
                if (j != self && r2 < tol2) found = true;
            }
        );
        return found;
    };
    auto inBasin = [&](const vec& p)
    {
        point q(Zero);
        for (int d = 0; d < D; ++d) q[d] = p[d];
        int ijk[D];
        return vox.cellOf(q, ijk) && basin[vox.index(ijk)];
    };

    // Test points for the fluid's cells in front of an open side: past
    // the wall marking of the voxels (0.9 max(dx, cell))
    const int kWet0 = 2;
    const int kWet1 = std::max(3, int(std::ceil(2*sd.cell/dx)) + 1);

    for (label i = 0; i < label(w.size()); ++i)
    {
        const vec& xi = w[i];
        // Each open side along the axes (no wall particle one spacing
        // away): the surface of the wall there if the fluid's cells
        // lie in front of it; its layers are counted backwards
        for (int d = 0; d < D; ++d)
        {
            for (int sgn = -1; sgn <= 1; sgn += 2)
            {
                vec e = vec::zero();
                e[d] = sgn*dx;
                if (wallNear(xi + e, i)) continue;
                bool wet = false;
                for (int k = kWet0; k <= kWet1 && !wet; ++k)
                {
                    wet = inBasin(xi + double(k)*e);
                }
                if (!wet) continue;
                label layers = 1;
                for (label k = 1; k < layersNeeded + 1; ++k)
                {
                    if (!wallNear(xi - double(k)*e, i)) break;
                    ++layers;
                }
                ++sd.nWet;
                if (layers < sd.layersMin)
                {
                    sd.layersMin = layers;
                    for (int c = 0; c < D; ++c) sd.thinAt[c] = xi[c];
                }
                if (layers < layersNeeded) ++sd.nThin;
            }
        }
    }
}


//- The voxel analysis of the particles (see sphCaseCheck.H)
template<int D>
sceneData analyseScene
(
    const vectorField& x,
    const labelField& type,
    const double dx,
    const double R,
    const vector& up,
    const boundBox& domain,
    const FixedList<bool, 3>& periodic,
    label& layersNeeded
)
{
    sceneData sd;
    sd.gravity = mag(up) > 0;

    voxels<D> vox(domain, periodic, dx, 4000000);
    sd.cell = vox.maxSide();
    sd.nCells = vox.size;
    markVoxels(vox, x, type, 0.9*std::max(dx, sd.cell));

    fluidHeights(sd, x, type, up, dx);

    // Height of each cell
    const cellHeights<D> s{vox, up};

    findRim(sd, vox, s);
    const std::vector<std::uint8_t> basin(findBasin(sd, vox, s));
    const label nFluidCells = findFreeSurface(sd, vox);
    findSpreading(sd, vox, s, basin, nFluidCells);
    if (!sd.enclosed)
    {
        findOpenDistance<D>(sd, x, type, domain, periodic);
    }

    layersNeeded = label(std::floor(R/dx + 0.5));
    countWallLayers(sd, vox, basin, x, type, dx, R, layersNeeded);

    return sd;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::SPH::sphCaseCheck::analyse
(
    const vectorField& x,
    const labelField& type
)
{
    const scalar gMag = mag(g_);
    const vector up(gMag > 0 ? vector(-g_/gMag) : vector(Zero));
    if (dim_ == 2)
    {
        scene_ = analyseScene<2>
        (
            x, type, dx_, R_, up, domain_, periodic_, layersNeeded_
        );
    }
    else
    {
        scene_ = analyseScene<3>
        (
            x, type, dx_, R_, up, domain_, periodic_, layersNeeded_
        );
    }
}


// ************************************************************************* //
