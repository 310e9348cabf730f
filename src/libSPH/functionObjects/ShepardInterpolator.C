#include "ShepardInterpolator.H"
#include "ParticleKind.H"
#include "error.H"
#include "numberFormat.H"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph
{

ShepardInterpolator::ShepardInterpolator(const ParticleFields& f, std::function<double(double, double)> W,
                                         double support, const PeriodicBox& periodic, int dimensions,
                                         bool withWalls)
    : W_(std::move(W)), support_(support), box_(periodic), dims_(dimensions)
{
    f.checkSizes();
    if (dims_ != 2 && dims_ != 3)
    {
        throw FatalError("Sampling needs 2 or 3 dimensions, not " + std::to_string(dims_));
    }
    if (!(support_ > 0) || !W_)
    {
        throw FatalError("Sampling needs the run's kernel (function and a positive support)");
    }
    for (int a = 0; a < 3; ++a)
    {
        const std::size_t sa = static_cast<std::size_t>(a);
        if (a >= dims_)
        {
            box_.periodic[sa] = false;  // 2-D: z is no direction of the case
        }
        else if (box_.periodic[sa] && !(box_.max[a] > box_.min[a]))
        {
            throw FatalError("Periodic direction " + std::string(1, "xyz"[a]) + " has no period: min "
                             + formatScalar(box_.min[a]) + ", max " + formatScalar(box_.max[a]));
        }
    }

    std::vector<int> fluid;
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        if (f.kind[i] == static_cast<int>(ParticleKind::fluid) || (withWalls && isBoundaryKind(f.kind[i])))
        {
            fluid.push_back(static_cast<int>(i));
        }
    }
    const std::size_t n = fluid.size();
    std::vector<Vector> x(n);
    lo_ = Vector();
    hi_ = Vector();
    for (std::size_t k = 0; k < n; ++k)
    {
        const std::size_t i = static_cast<std::size_t>(fluid[k]);
        // The solver keeps positions wrapped; wrapping again costs nothing
        // and makes the image search below rely on nothing outside.
        x[k] = box_.wrap(f.position[i]);
        radiusMax_ = std::max(radiusMax_, support_ * f.h[i]);
        for (int a = 0; a < dims_; ++a)
        {
            lo_[a] = k == 0 ? x[k][a] : std::min(lo_[a], x[k][a]);
            hi_[a] = k == 0 ? x[k][a] : std::max(hi_[a], x[k][a]);
        }
    }
    if (n == 0)
    {
        cellStart_.assign(2, 0);
        return;
    }

    // Cells of at least the largest support radius, so that a point's
    // neighbours lie in the 3^D cells around it. A few huge h (or a tiny one
    // with widely spread particles) must not make the grid explode: the
    // cells grow until there are no more than about 4 per particle.
    cell_ = radiusMax_ > 0 ? radiusMax_ : 1;
    const double cap = std::max(64.0, 4.0 * static_cast<double>(n));
    while (true)
    {
        double total = 1;
        for (int a = 0; a < dims_; ++a)
        {
            total *= std::floor((hi_[a] - lo_[a]) / cell_) + 1;
        }
        if (total <= cap)
        {
            break;
        }
        cell_ *= 1.5;
    }
    for (int a = 0; a < dims_; ++a)
    {
        n_[static_cast<std::size_t>(a)] = static_cast<int>(std::floor((hi_[a] - lo_[a]) / cell_)) + 1;
    }

    // Counting sort by cell (stable, so the sums are in particle order
    // within a cell and the result does not depend on a thread count).
    const std::size_t nCells = static_cast<std::size_t>(n_[0]) * static_cast<std::size_t>(n_[1])
                             * static_cast<std::size_t>(n_[2]);
    std::vector<int> cellOf(n);
    cellStart_.assign(nCells + 1, 0);
    for (std::size_t k = 0; k < n; ++k)
    {
        std::array<int, 3> c{{0, 0, 0}};
        for (int a = 0; a < dims_; ++a)
        {
            const std::size_t sa = static_cast<std::size_t>(a);
            c[sa] = std::min(n_[sa] - 1, std::max(0, static_cast<int>(std::floor((x[k][a] - lo_[a]) / cell_))));
        }
        cellOf[k] = (c[2] * n_[1] + c[1]) * n_[0] + c[0];
        ++cellStart_[static_cast<std::size_t>(cellOf[k]) + 1];
    }
    for (std::size_t c = 0; c < nCells; ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
    }
    std::vector<int> next(cellStart_.begin(), cellStart_.end() - 1);
    particle_.resize(n);
    x_.resize(n);
    h_.resize(n);
    volume_.resize(n);
    for (std::size_t k = 0; k < n; ++k)
    {
        const std::size_t slot = static_cast<std::size_t>(next[static_cast<std::size_t>(cellOf[k])]++);
        const std::size_t i = static_cast<std::size_t>(fluid[k]);
        particle_[slot] = fluid[k];
        x_[slot] = x[k];
        h_[slot] = f.h[i];
        volume_[slot] = f.mass[i] / f.rho[i];
    }
}

void ShepardInterpolator::addCellRange(const Vector& y, std::vector<Weight>& out, double& sum) const
{
    std::array<int, 3> from{{0, 0, 0}}, to{{0, 0, 0}};
    for (int a = 0; a < dims_; ++a)
    {
        const std::size_t sa = static_cast<std::size_t>(a);
        const double c = std::floor((y[a] - lo_[a]) / cell_);
        // A point more than a cell outside the grid reaches no particle
        // (and its cell index might not fit an int).
        if (c < -1 || c > n_[sa])
        {
            return;
        }
        from[sa] = std::max(0, static_cast<int>(c) - 1);
        to[sa] = std::min(n_[sa] - 1, static_cast<int>(c) + 1);
    }
    for (int cz = from[2]; cz <= to[2]; ++cz)
    {
        for (int cy = from[1]; cy <= to[1]; ++cy)
        {
            const int row = (cz * n_[1] + cy) * n_[0];
            const std::size_t first = static_cast<std::size_t>(cellStart_[static_cast<std::size_t>(row + from[0])]);
            const std::size_t last = static_cast<std::size_t>(cellStart_[static_cast<std::size_t>(row + to[0]) + 1]);
            for (std::size_t k = first; k < last; ++k)
            {
                const double dx = y.x - x_[k].x;
                const double dy = y.y - x_[k].y;
                const double dz = dims_ == 3 ? y.z - x_[k].z : 0.0;
                const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
                if (r < support_ * h_[k])
                {
                    const double w = W_(r, h_[k]) * volume_[k];
                    if (w != 0)
                    {
                        out.push_back({particle_[k], w});
                        sum += w;
                    }
                }
            }
        }
    }
}

double ShepardInterpolator::weights(const Vector& x, std::vector<Weight>& out) const
{
    out.clear();
    double sum = 0;
    if (particle_.empty())
    {
        return 0;
    }
    // Every image x + k L (periodic axes) that comes within a support of the
    // particles' box; the particles themselves are all in [min, max).
    std::array<long, 3> kFrom{{0, 0, 0}}, kTo{{0, 0, 0}};
    const Vector L = box_.length();
    for (int a = 0; a < dims_; ++a)
    {
        const std::size_t sa = static_cast<std::size_t>(a);
        if (box_.periodic[sa])
        {
            kFrom[sa] = static_cast<long>(std::ceil((lo_[a] - radiusMax_ - x[a]) / L[a]));
            kTo[sa] = static_cast<long>(std::floor((hi_[a] + radiusMax_ - x[a]) / L[a]));
        }
    }
    for (long kz = kFrom[2]; kz <= kTo[2]; ++kz)
    {
        for (long ky = kFrom[1]; ky <= kTo[1]; ++ky)
        {
            for (long kx = kFrom[0]; kx <= kTo[0]; ++kx)
            {
                const Vector y(x.x + static_cast<double>(kx) * L.x, x.y + static_cast<double>(ky) * L.y,
                               x.z + static_cast<double>(kz) * L.z);
                addCellRange(y, out, sum);
            }
        }
    }
    return sum;
}

} // namespace sph
