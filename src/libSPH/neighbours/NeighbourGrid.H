#pragma once
// The cell grid of the neighbour search as plain values and pointers, so
// that the OpenMP loops (through CellList) and the CUDA kernels (through the
// device arrays) walk neighbours with the same code: particles sorted by
// cell, cellStart[c] .. cellStart[c + 1] the range of cell c, periodic
// directions wrapped over whole cells with the image offset applied.
// (std::array's constexpr members serve device code under nvcc's
// --expt-relaxed-constexpr, which the CUDA build sets.)
#include "SplitPosition.H"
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
    // The offset of the image nearest to a separation d = x_i - x_j along
    // the periodic axes (x_i - (x_j + offset) is the short way round): the
    // one the cell walk applies to a pair closer than half the period (a
    // period holds at least 2.5 search radii, CellList::geometry).
    SPH_HD Vector nearestImageOffset(const Vector& d) const
    {
        Vector s;
        for (int a = 0; a < 3; ++a)
        {
            const double L = max[a] - min[a];
            s[a] = !periodic[a] ? 0.0 : (d[a] > 0.5 * L ? L : (d[a] < -0.5 * L ? -L : 0.0));
        }
        return s;
    }
    // x_i - x_j the short way round (both list walks' image, in double).
    SPH_HD Vector imageSeparation(const Vector& xi, const Vector& xj) const
    {
        return xi - (xj + nearestImageOffset(xi - xj));
    }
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
    // spans two cells each way, and prunes the ones out of reach.
    static constexpr int cellsPerRadius = 2;

    int n[3] = {1, 1, 1};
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

    SPH_HD int cellOf(const Vector& x) const
    {
        return (cellCoordinate(x.z, 2) * n[1] + cellCoordinate(x.y, 1)) * n[0] + cellCoordinate(x.x, 0);
    }

    // Calls f(j, rij, r2) for every particle j != i with |rij| < radius,
    // rij = x_i - x_j with the periodic image offset applied. x[j] gives
    // the position of j (a Vector array or an accessor of packed particles);
    // every walk calls f(j, ...) right after reading x[j] and reads no
    // other position in between, which PackedRecordCursor relies on
    // (ParticleRates.H: the body takes the rest of the record x[j] began).
    // Through the list where it covers i and the radius (same pairs, same
    // order, same arithmetic), else through the cells. i < 0: xi is a point
    // of no particle (the list holds particle i's neighbours: the cells).
    // Positions of either kind: Vector (rij a Vector, r2 a double) or
    // SplitPosition (SplitPosition.H: the list gives rij and r2 in float,
    // the cells in double, to within an ulp of the same float values).
    template<class Position, class Positions, class F>
    SPH_HD void forEachNeighbour(int i, const Position& xi, const Positions& x, double radius, F&& f) const
    {
        const double r2max = radius * radius;
        if (list.covers(i, radius))
        {
            walkList(i, xi, x, r2max, f);
            return;
        }
        walkCells(i, positionValue(xi), x, r2max, f);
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
    static SPH_HD double square(double v) { return v * v; }

    template<class Positions, class F>
    SPH_HD void walkList(int i, const Vector& xi, const Positions& x, double r2max, F& f) const
    {
        const int count = list.count[i];
        const bool periodic = box.any();
        // i's column of the list, stepped through by pointer (the
        // index k * stride + i cost a 64-bit multiply a candidate)
        const int* entry = list.entries + i;
        for (int k = 0; k < count; ++k, entry += list.stride)
        {
            const int j = *entry;
            const Vector& xj = x[j];
            // Without periodic axes the offset is zero: no image to
            // find (the same rij, bit for bit, in fewer operations).
            const Vector rij = periodic ? box.imageSeparation(xi, xj) : xi - xj;
            const double r2 = magSqr(rij);
            if (r2 < r2max)
            {
                f(j, rij, r2);
            }
        }
    }

    // The float records' walk: rij in float from the split positions; a
    // pair farther apart along a periodic axis than half its period (one
    // across the boundary, a few in a hundred) takes its image in double.
    template<class Positions, class F>
    SPH_HD void walkList(int i, const SplitPosition& xi, const Positions& x, double r2maxD, F& f) const
    {
        const int count = list.count[i];
        const bool periodic = box.any();
        const float r2max = float(r2maxD);
        const Vector L = box.length();
        const VectorT<float> half(box.periodic[0] ? float(0.5 * L.x) : 3e38f, box.periodic[1] ? float(0.5 * L.y) : 3e38f,
                                  box.periodic[2] ? float(0.5 * L.z) : 3e38f);
        const int* entry = list.entries + i;
        for (int k = 0; k < count; ++k, entry += list.stride)
        {
            const int j = *entry;
            const SplitPosition xj = x[j];
            VectorT<float> rij = separation(xi, xj);
            if (periodic
                && (std::fabs(rij.x) > half.x || std::fabs(rij.y) > half.y || std::fabs(rij.z) > half.z))
            {
                rij = vectorCast<float>(box.imageSeparation(xi.value(), xj.value()));
            }
            const float r2 = magSqr(rij);
            if (r2 < r2max)
            {
                f(j, rij, r2);
            }
        }
    }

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
                // The cells along x of a row that does not wrap are
                // contiguous in cell order: one range, as DualSPHysics walks them.
                const int row = (cz * n[1] + cy) * n[0];
                if (!box.periodic[0] || (x0 >= 0 && x1 < n[0]))
                {
                    const int lo = x0 < 0 ? 0 : x0, hi = x1 >= n[0] ? n[0] - 1 : x1;
                    if (lo <= hi)
                    {
                        visitRange(i, xi, x, cellStart[row + lo], cellStart[row + hi + 1], Vector(0, sy, sz), r2max,
                                   g);
                    }
                    continue;
                }
                for (int cx = x0; cx <= x1; ++cx)
                {
                    int wx = cx;
                    double sx = 0;
                    if (wx < 0 || wx >= n[0])
                    {
                        sx = wx < 0 ? -L.x : L.x;
                        wx = wx < 0 ? wx + n[0] : wx - n[0];
                    }
                    visitRange(i, xi, x, cellStart[row + wx], cellStart[row + wx + 1], Vector(sx, sy, sz), r2max,
                               g);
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
            const Vector rij = xi - (positionValue(x[j]) + shift);
            const double r2 = magSqr(rij);
            if (r2 < r2max)
            {
                g(j, rij, r2);
            }
        }
    }
};

} // namespace sph
