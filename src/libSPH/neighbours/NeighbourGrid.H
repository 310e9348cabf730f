#pragma once
// The cell grid of the neighbour search as plain values and pointers, so
// that the OpenMP loops (through CellList) and the CUDA kernels (through the
// device arrays) walk neighbours with the same code: particles sorted by
// cell, cellStart[c] .. cellStart[c + 1] the range of cell c, periodic
// directions wrapped over whole cells with the image offset applied.
// (std::array's constexpr members serve device code under nvcc's
// --expt-relaxed-constexpr, which the CUDA build sets.)
#include "Vector.H"

#include <array>
#include <cmath>

namespace sph
{

struct PeriodicBox
{
    std::array<bool, 3> periodic{{false, false, false}};
    Vector min, max;  // the period along each periodic axis

    SPH_HD Vector length() const { return max - min; }
    SPH_HD bool any() const { return periodic[0] || periodic[1] || periodic[2]; }
    // Brings a position back into [min, max) along the periodic axes.
    SPH_HD Vector wrap(Vector x) const
    {
        for (int a = 0; a < 3; ++a)
        {
            if (periodic[a])
            {
                const double L = max[a] - min[a];
                if (x[a] < min[a])
                {
                    x[a] += L * std::ceil((min[a] - x[a]) / L);
                }
                else if (x[a] >= max[a])
                {
                    x[a] -= L * std::floor((x[a] - min[a]) / L);
                }
                if (x[a] >= max[a])  // round-off at the upper end
                {
                    x[a] = min[a];
                }
            }
        }
        return x;
    }
};

// An optional neighbour list beside the cells (the GPU backend's): for
// particle i, count[i] entries entries[k * stride + i], k < count[i], each
// a particle index, in the order the cell walk visits them, for the
// positions and radius the list was filled with. The periodic image of a
// listed pair is the nearest one (found again at each walk), so that the
// list still serves after the particles have moved (and wrapped) by less
// than half the radius's slack: one list serves both evaluations of a
// symplectic step. Read through the list, a warp runs the pair body once
// per listed neighbour instead of once per candidate any of its threads
// has in range (doc/cuda.md, "Neighbour lists").
struct NeighbourList
{
    const int* entries = nullptr;
    const int* count = nullptr;
    int capacity = 0;     // entries per particle
    long stride = 0;      // the particle count
    double radius = 0;    // the radius the list was filled with

    // i < 0: a point that is no particle (a mirror point): never listed.
    SPH_HD bool covers(int i, double r) const { return entries && i >= 0 && r <= radius && count[i] <= capacity; }
};

struct NeighbourGrid
{
    // Cells are half the search radius wide (CellList::geometry): a walk
    // spans two cells each way, and prunes the ones out of reach. The cells
    // are numbered in blocks of 2 x 2 (x 2), a block's cells one after the
    // other, the blocks row by row: sorted by that key, the particles of a
    // block (a cube of the search radius) are contiguous, so a particle's
    // neighbours lie in as few index ranges as with cells of the full
    // radius (the gathers of the pair passes touch as few cache lines).
    static constexpr int cellsPerRadius = 2;

    int n[3] = {1, 1, 1};
    int blocks[3] = {1, 1, 1};       // ceil(n / 2) along each axis used
    double size[3] = {1, 1, 1};
    Vector origin;
    PeriodicBox box;
    int dims = 3;
    const int* cellStart = nullptr;  // nCells + 1 entries
    const int* sorted = nullptr;     // particle of sorted slot k; nullptr: the identity
    NeighbourList list;              // empty: every walk goes through the cells

    SPH_HD int cellCoordinate(double xa, int a) const
    {
        const int k = static_cast<int>(std::floor((xa - origin[a]) / size[a]));
        return k < 0 ? 0 : (k >= n[a] ? n[a] - 1 : k);
    }

    // Cells in a block: 4 in 2-D, 8 in 3-D.
    SPH_HD int cellsPerBlock() const { return dims == 3 ? 8 : 4; }

    // The key of cell (cx, cy, cz): its block's index, then its place in the block.
    SPH_HD int cellKey(int cx, int cy, int cz) const
    {
        const int block = ((cz >> 1) * blocks[1] + (cy >> 1)) * blocks[0] + (cx >> 1);
        return block * cellsPerBlock() + (((cz & 1) << 2) | ((cy & 1) << 1) | (cx & 1));
    }

    // Keys run from 0 to keyCount() - 1 (some, in blocks cut by the grid's end, hold no cell).
    SPH_HD long keyCount() const { return static_cast<long>(blocks[0]) * blocks[1] * blocks[2] * cellsPerBlock(); }

    SPH_HD int cellOf(const Vector& x) const
    {
        return cellKey(cellCoordinate(x.x, 0), cellCoordinate(x.y, 1), cellCoordinate(x.z, 2));
    }

    // Calls f(j, rij, r2) for every particle j != i with |rij| < radius,
    // rij = x_i - x_j with the periodic image offset applied. x[j] gives
    // the position of j (a Vector array or an accessor of packed particles).
    // Through the list where it covers i and the radius (same pairs, same
    // order, same arithmetic), else through the cells. i < 0: xi is a point
    // of no particle (the list holds particle i's neighbours: the cells).
    template<class Positions, class F>
    SPH_HD void forEachNeighbour(int i, const Vector& xi, const Positions& x, double radius, F&& f) const
    {
        const double r2max = radius * radius;
        if (list.covers(i, radius))
        {
            const int count = list.count[i];
            const Vector L = box.length();
            for (int k = 0; k < count; ++k)
            {
                const int j = list.entries[k * list.stride + i];
                const Vector& xj = x[j];
                const Vector shift(nearestImage(xi.x - xj.x, 0, L.x), nearestImage(xi.y - xj.y, 1, L.y),
                                   nearestImage(xi.z - xj.z, 2, L.z));
                const Vector rij = xi - (xj + shift);
                const double r2 = magSqr(rij);
                if (r2 < r2max)
                {
                    f(j, rij, r2);
                }
            }
            return;
        }
        walkCells(i, xi, x, r2max, f);
    }

    // Fills particle i's row of a list for the given radius through the
    // cells: writes up to capacity entries, returns the full count (a count
    // above the capacity sends i's walks back to the cells).
    template<class Positions>
    SPH_HD int fillNeighbourList(int i, const Vector& xi, const Positions& x, double radius, int* entries,
                                 int capacity, long stride) const
    {
        int count = 0;
        walkCells(i, xi, x, radius * radius, [&](int j, const Vector&, double) {
            if (count < capacity)
            {
                entries[count * stride + i] = j;
            }
            ++count;
        });
        return count;
    }

private:
    // The offset of the image of j nearest to i along an axis (d = x_i - x_j):
    // the one the cell walk applies to a pair within a third of the period.
    SPH_HD double nearestImage(double d, int axis, double L) const
    {
        if (!box.periodic[axis])
        {
            return 0.0;
        }
        return d > 0.5 * L ? L : (d < -0.5 * L ? -L : 0.0);
    }

    static SPH_HD double square(double v) { return v * v; }

    // The distance along axis a from xa to the slab of (unwrapped) cell k:
    // the smallest |x_a - x_j,a| any particle of that cell (or of its
    // periodic image) can have.
    SPH_HD double slabDistance(double xa, int k, int a) const
    {
        const double lo = origin[a] + k * size[a], hi = lo + size[a];
        return xa < lo ? lo - xa : (xa > hi ? xa - hi : 0.0);
    }

    // Whether no particle of a cell at these slab distances can be within
    // the radius. The margin keeps a candidate whose rounding puts it a
    // hair outside its cell: the pruned walk visits exactly the pairs of
    // the full one.
    static SPH_HD bool outOfReach(double d2, double r2max) { return d2 > r2max * (1 + 1e-9); }

    // The cell walk: g(j, rij, r2) for every j != i with r2 < r2max, over
    // the cells within cellsPerRadius of i's along each axis, leaving out
    // the rows (and the cells at a row's ends) that lie farther from x_i
    // than the radius: about the ball grown by a cell instead of the cube
    // of twice the radius (3-D: 11 against 31 radius^3 of candidates).
    template<class Positions, class G>
    SPH_HD void walkCells(int i, const Vector& xi, const Positions& x, double r2max, G&& g) const
    {
        constexpr int reach = cellsPerRadius;
        const int c[3] = {cellCoordinate(xi.x, 0), cellCoordinate(xi.y, 1), cellCoordinate(xi.z, 2)};
        const Vector L = box.length();
        const int rz = dims == 3 ? reach : 0;
        for (int oz = -rz; oz <= rz; ++oz)
        {
            int cz = c[2] + oz;
            const double dz = dims == 3 ? slabDistance(xi.z, cz, 2) : 0.0;
            if (outOfReach(dz * dz, r2max))
            {
                continue;
            }
            double sz = 0;
            if (cz < 0 || cz >= n[2])
            {
                if (!box.periodic[2]) continue;
                sz = cz < 0 ? -L.z : L.z;
                cz = cz < 0 ? cz + n[2] : cz - n[2];
            }
            for (int oy = -reach; oy <= reach; ++oy)
            {
                int cy = c[1] + oy;
                const double dy = slabDistance(xi.y, cy, 1);
                const double d2 = dy * dy + dz * dz;
                if (outOfReach(d2, r2max))
                {
                    continue;
                }
                double sy = 0;
                if (cy < 0 || cy >= n[1])
                {
                    if (!box.periodic[1]) continue;
                    sy = cy < 0 ? -L.y : L.y;
                    cy = cy < 0 ? cy + n[1] : cy - n[1];
                }
                int x0 = c[0] - reach, x1 = c[0] + reach;
                while (x0 < c[0] && outOfReach(square(slabDistance(xi.x, x0, 0)) + d2, r2max)) ++x0;
                while (x1 > c[0] && outOfReach(square(slabDistance(xi.x, x1, 0)) + d2, r2max)) --x1;
                // The row's cells in key order where they follow each other
                // (the two of a block along x): one range for each such run.
                int runBegin = 0, runEnd = 0;  // key range of the current run
                double runShift = 0;
                for (int cx = x0; cx <= x1; ++cx)
                {
                    int wx = cx;
                    double sx = 0;
                    if (wx < 0 || wx >= n[0])
                    {
                        if (!box.periodic[0]) continue;
                        sx = wx < 0 ? -L.x : L.x;
                        wx = wx < 0 ? wx + n[0] : wx - n[0];
                    }
                    const int key = cellKey(wx, cy, cz);
                    if (runEnd > runBegin && key == runEnd && sx == runShift)
                    {
                        ++runEnd;
                        continue;
                    }
                    if (runEnd > runBegin)
                    {
                        visitRange(i, xi, x, cellStart[runBegin], cellStart[runEnd], Vector(runShift, sy, sz), r2max,
                                   g);
                    }
                    runBegin = key;
                    runEnd = key + 1;
                    runShift = sx;
                }
                if (runEnd > runBegin)
                {
                    visitRange(i, xi, x, cellStart[runBegin], cellStart[runEnd], Vector(runShift, sy, sz), r2max, g);
                }
            }
        }
    }

    // The image of a cell beyond the period: its particles sit at x_j + shift.
    template<class Positions, class G>
    SPH_HD void visitRange(int i, const Vector& xi, const Positions& x, int begin, int end, const Vector& shift,
                           double r2max, G& g) const
    {
        for (int k = begin; k < end; ++k)
        {
            const int j = sorted ? sorted[k] : k;
            if (j == i)
            {
                continue;
            }
            const Vector rij = xi - (x[j] + shift);
            const double r2 = magSqr(rij);
            if (r2 < r2max)
            {
                g(j, rij, r2);
            }
        }
    }
};

} // namespace sph
