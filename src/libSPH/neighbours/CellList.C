#include "CellList.H"
#include "error.H"
#include "numberFormat.H"

#include <algorithm>
#include <limits>

namespace sph
{

void CellList::build(const std::vector<Vector>& x, double radius, const PeriodicBox& box, int dimensions)
{
    Vector lo(std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), 0);
    Vector hi(-std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(), 0);
    if (dimensions == 3)
    {
        lo.z = std::numeric_limits<double>::max();
        hi.z = -std::numeric_limits<double>::max();
    }
    double lx = lo.x, ly = lo.y, lz = lo.z, hx = hi.x, hy = hi.y, hz = hi.z;
    const long np = static_cast<long>(x.size());
#pragma omp parallel for reduction(min : lx, ly, lz) reduction(max : hx, hy, hz) schedule(static)
    for (long i = 0; i < np; ++i)
    {
        const Vector& p = x[static_cast<std::size_t>(i)];
        lx = std::min(lx, p.x);
        ly = std::min(ly, p.y);
        hx = std::max(hx, p.x);
        hy = std::max(hy, p.y);
        if (dimensions == 3)
        {
            lz = std::min(lz, p.z);
            hz = std::max(hz, p.z);
        }
    }
    lo = Vector(lx, ly, lz);
    hi = Vector(hx, hy, hz);
    if (x.empty())
    {
        lo = hi = Vector();
    }
    grid_ = geometry(lo, hi, radius, box, dimensions);
    const std::size_t nCells = static_cast<std::size_t>(grid_.n[0]) * static_cast<std::size_t>(grid_.n[1])
        * static_cast<std::size_t>(grid_.n[2]);
    // Counting sort by cell: stable, so equal states give equal orders.
    cellStart_.assign(nCells + 1, 0);
    particleCell_.resize(x.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < np; ++i)
    {
        particleCell_[static_cast<std::size_t>(i)] = grid_.cellOf(x[static_cast<std::size_t>(i)]);
    }
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        ++cellStart_[static_cast<std::size_t>(particleCell_[i]) + 1];
    }
    for (std::size_t k = 0; k < nCells; ++k)
    {
        cellStart_[k + 1] += cellStart_[k];
    }
    sorted_.resize(x.size());
    std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        sorted_[static_cast<std::size_t>(fill[static_cast<std::size_t>(particleCell_[i])]++)] = static_cast<int>(i);
    }
}

NeighbourGrid CellList::geometry(Vector lo, Vector hi, double radius, const PeriodicBox& box, int dimensions)
{
    NeighbourGrid g;
    constexpr int perRadius = NeighbourGrid::cellsPerRadius;
    const double cellSize = radius / perRadius;
    g.box = box;
    g.dims = dimensions;
    for (int a = 0; a < 3; ++a)
    {
        if (a >= dimensions)
        {
            g.n[a] = 1;
            g.size[a] = 1;
            g.origin[a] = 0;
        }
        else if (box.periodic[a])
        {
            const double L = box.max[a] - box.min[a];
            g.n[a] = static_cast<int>(std::floor(L / cellSize));
            if (g.n[a] < 2 * perRadius + 1)
            {
                throw FatalError("The periodic length " + formatScalar(L) + " is shorter than 2.5 search radii ("
                                 + formatScalar(radius) + "): a particle would meet its own image");
            }
            g.size[a] = L / g.n[a];
            g.origin[a] = box.min[a];
        }
        else
        {
            const double span = hi[a] - lo[a];
            const double cells = std::floor(span / cellSize) + 1;
            if (cells > 1e8)
            {
                throw FatalError("The particles span " + formatScalar(span) + " along axis " + std::to_string(a)
                                 + ": too many cells (a particle far away?)");
            }
            g.n[a] = static_cast<int>(cells);
            g.size[a] = cellSize;
            g.origin[a] = lo[a];
        }
    }
    const double nCells = double(g.n[0]) * double(g.n[1]) * double(g.n[2]);
    if (nCells > 2e8)
    {
        throw FatalError("The neighbour search needs " + formatScalar(nCells) + " cells: the particles are spread too far");
    }
    return g;
}

void CellList::markReordered()
{
    for (std::size_t k = 0; k < sorted_.size(); ++k)
    {
        sorted_[k] = static_cast<int>(k);
    }
}

bool CellList::isIdentity() const
{
    for (std::size_t k = 0; k < sorted_.size(); ++k)
    {
        if (sorted_[k] != static_cast<int>(k))
        {
            return false;
        }
    }
    return true;
}

} // namespace sph
