#include "CellList.H"
#include "error.H"
#include "numberFormat.H"

#include <algorithm>
#include <limits>

namespace sph
{

Vector PeriodicBox::wrap(Vector x) const
{
    for (int a = 0; a < 3; ++a)
    {
        if (periodic[static_cast<std::size_t>(a)])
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

void CellList::build(const std::vector<Vector>& x, double cellSize, const PeriodicBox& box, int dimensions)
{
    box_ = box;
    dims_ = dimensions;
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
    for (int a = 0; a < 3; ++a)
    {
        const std::size_t sa = static_cast<std::size_t>(a);
        if (a >= dimensions)
        {
            n_[sa] = 1;
            size_[sa] = 1;
            origin_[a] = 0;
        }
        else if (box.periodic[sa])
        {
            const double L = box.max[a] - box.min[a];
            n_[sa] = static_cast<int>(std::floor(L / cellSize));
            if (n_[sa] < 3)
            {
                throw FatalError("The periodic length " + formatScalar(L) + " holds fewer than 3 kernel supports ("
                                 + formatScalar(cellSize) + "): a particle would meet its own image");
            }
            size_[sa] = L / n_[sa];
            origin_[a] = box.min[a];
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
            n_[sa] = static_cast<int>(cells);
            size_[sa] = cellSize;
            origin_[a] = lo[a];
        }
    }
    const std::size_t nCells = static_cast<std::size_t>(n_[0]) * static_cast<std::size_t>(n_[1]) * static_cast<std::size_t>(n_[2]);
    if (nCells > 200000000)
    {
        throw FatalError("The neighbour search needs " + std::to_string(nCells) + " cells: the particles are spread too far");
    }
    // Counting sort by cell: stable, so equal states give equal orders.
    cellStart_.assign(nCells + 1, 0);
    particleCell_.resize(x.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < np; ++i)
    {
        std::array<int, 3> c;
        particleCell_[static_cast<std::size_t>(i)] = cellOf(x[static_cast<std::size_t>(i)], c);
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
