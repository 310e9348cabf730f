#pragma once
// Cell-linked list for the neighbour search: cells of at least the kernel
// support, particles sorted by cell (counting sort, stable), cell ranges.
// Periodic directions wrap over whole cells and hand the image offset to the
// caller, so no particle is copied.
#include "Vector.H"

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace sph
{

struct PeriodicBox
{
    std::array<bool, 3> periodic{{false, false, false}};
    Vector min, max;  // the period along each periodic axis

    Vector length() const { return max - min; }
    bool any() const { return periodic[0] || periodic[1] || periodic[2]; }
    // Brings a position back into [min, max) along the periodic axes.
    Vector wrap(Vector x) const;
};

class CellList
{
public:
    // Builds the cells for these positions; cellSize >= support radius.
    // Throws FatalError when a periodic length holds fewer than 3 cells.
    void build(const std::vector<Vector>& x, double cellSize, const PeriodicBox& box, int dimensions);

    // Particles in cell order: sorted()[k] is a particle index.
    const std::vector<int>& sorted() const { return sorted_; }
    // True when sorted() is the identity (the caller reordered its data).
    bool isIdentity() const;

    // The caller has reordered its particles by sorted(): the cells stay
    // valid for the new order, with sorted() the identity (saves a build).
    void markReordered();

    // Calls f(j, rij, r2) for every particle j != i with |rij| < radius,
    // rij = x_i - x_j with the periodic image offset applied.
    template<class F>
    void forEachNeighbour(int i, const Vector& xi, const std::vector<Vector>& x, double radius, F&& f) const;

    std::size_t nCells() const { return cellStart_.size() - 1; }
    const std::array<int, 3>& cellCounts() const { return n_; }
    double cellSize(int axis) const { return size_[static_cast<std::size_t>(axis)]; }

private:
    int cellOf(const Vector& x, std::array<int, 3>& c) const;

    std::array<int, 3> n_{{1, 1, 1}};
    std::array<double, 3> size_{{1, 1, 1}};
    Vector origin_;
    PeriodicBox box_;
    int dims_ = 3;
    std::vector<int> cellStart_;  // size nCells + 1
    std::vector<int> sorted_;
    std::vector<int> particleCell_;
};

inline int CellList::cellOf(const Vector& x, std::array<int, 3>& c) const
{
    for (int a = 0; a < 3; ++a)
    {
        const std::size_t sa = static_cast<std::size_t>(a);
        int k = static_cast<int>(std::floor((x[a] - origin_[a]) / size_[sa]));
        k = k < 0 ? 0 : (k >= n_[sa] ? n_[sa] - 1 : k);
        c[sa] = k;
    }
    return (c[2] * n_[1] + c[1]) * n_[0] + c[0];
}

template<class F>
void CellList::forEachNeighbour(int i, const Vector& xi, const std::vector<Vector>& x, double radius, F&& f) const
{
    std::array<int, 3> c;
    cellOf(xi, c);
    const double r2max = radius * radius;
    const Vector L = box_.length();
    const int dz = dims_ == 3 ? 1 : 0;
    for (int oz = -dz; oz <= dz; ++oz)
    {
        int cz = c[2] + oz;
        double sz = 0;
        if (cz < 0 || cz >= n_[2])
        {
            if (!box_.periodic[2]) continue;
            sz = cz < 0 ? -L.z : L.z;
            cz = cz < 0 ? cz + n_[2] : cz - n_[2];
        }
        for (int oy = -1; oy <= 1; ++oy)
        {
            int cy = c[1] + oy;
            double sy = 0;
            if (cy < 0 || cy >= n_[1])
            {
                if (!box_.periodic[1]) continue;
                sy = cy < 0 ? -L.y : L.y;
                cy = cy < 0 ? cy + n_[1] : cy - n_[1];
            }
            for (int ox = -1; ox <= 1; ++ox)
            {
                int cx = c[0] + ox;
                double sx = 0;
                if (cx < 0 || cx >= n_[0])
                {
                    if (!box_.periodic[0]) continue;
                    sx = cx < 0 ? -L.x : L.x;
                    cx = cx < 0 ? cx + n_[0] : cx - n_[0];
                }
                // The image of a cell beyond the period: its particles sit at x_j + s.
                const Vector shift(sx, sy, sz);
                const int cell = (cz * n_[1] + cy) * n_[0] + cx;
                for (int k = cellStart_[static_cast<std::size_t>(cell)]; k < cellStart_[static_cast<std::size_t>(cell) + 1]; ++k)
                {
                    const int j = sorted_[static_cast<std::size_t>(k)];
                    if (j == i)
                    {
                        continue;
                    }
                    const Vector rij = xi - (x[static_cast<std::size_t>(j)] + shift);
                    const double r2 = magSqr(rij);
                    if (r2 < r2max)
                    {
                        f(j, rij, r2);
                    }
                }
            }
        }
    }
}

} // namespace sph
