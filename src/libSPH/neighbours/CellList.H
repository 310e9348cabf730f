#pragma once
// Cell-linked list for the neighbour search: cells of half the search
// radius, particles sorted by cell (counting sort, stable), cell ranges.
// Periodic directions wrap over whole cells and hand the image offset to the
// caller, so no particle is copied.
#include "NeighbourGrid.H"

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace sph
{

class CellList
{
public:
    // Builds the cells for these positions and a search radius >= the
    // support. Throws FatalError when a periodic length is shorter than
    // 2.5 radii (five cells: each a distinct image in a walk).
    void build(const std::vector<Vector>& x, double radius, const PeriodicBox& box, int dimensions);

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
    std::array<int, 3> cellCounts() const { return {{grid_.n[0], grid_.n[1], grid_.n[2]}}; }
    double cellSize(int axis) const { return grid_.size[axis]; }

    // The grid with pointers into this list (valid until the next build).
    NeighbourGrid view() const
    {
        NeighbourGrid g = grid_;
        g.cellStart = cellStart_.data();
        g.sorted = sorted_.data();
        return g;
    }

    // The grid geometry (cell counts, sizes, origin) these positions need.
    static NeighbourGrid geometry(Vector lo, Vector hi, double radius, const PeriodicBox& box, int dimensions);

private:
    NeighbourGrid grid_;
    std::vector<int> cellStart_;  // size nCells + 1
    std::vector<int> sorted_;
    std::vector<int> particleCell_;
};

template<class F>
void CellList::forEachNeighbour(int i, const Vector& xi, const std::vector<Vector>& x, double radius, F&& f) const
{
    view().forEachNeighbour(i, xi, x.data(), radius, f);
}

} // namespace sph
