#pragma once
// The particle lattice: points at origin + (i + 1/2) dp along each axis
// (z = 0 in 2-D). Cell-centred points never fall on the faces of the domain
// box, so a wall of N layers outside a face holds exactly N layers, and a
// periodic length L = n dp tiles exactly with its images.
#include "Vector.H"
#include "geometry/BoundBox.H"

#include <array>
#include <cmath>
#include <cstdint>

namespace sph
{

struct LatticeIndex
{
    long i = 0, j = 0, k = 0;
    bool operator==(const LatticeIndex& o) const { return i == o.i && j == o.j && k == o.k; }
};

struct LatticeIndexHash
{
    std::size_t operator()(const LatticeIndex& a) const
    {
        std::uint64_t h = static_cast<std::uint64_t>(a.i) * 0x9E3779B97F4A7C15ull;
        h ^= static_cast<std::uint64_t>(a.j) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
        h ^= static_cast<std::uint64_t>(a.k) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
        return static_cast<std::size_t>(h);
    }
};

class Lattice
{
public:
    Lattice(const Vector& origin, double dp, int dimensions) : origin_(origin), dp_(dp), dims_(dimensions) {}

    Vector point(const LatticeIndex& n) const
    {
        return {origin_.x + (static_cast<double>(n.i) + 0.5) * dp_,
                origin_.y + (static_cast<double>(n.j) + 0.5) * dp_,
                dims_ == 2 ? 0.0 : origin_.z + (static_cast<double>(n.k) + 0.5) * dp_};
    }

    // Index range [lo, hi] per axis of the points that can lie in box.
    void range(const BoundBox& box, std::array<long, 3>& lo, std::array<long, 3>& hi) const
    {
        for (int a = 0; a < 3; ++a)
        {
            if (a == 2 && dims_ == 2)
            {
                lo[a] = hi[a] = 0;
                continue;
            }
            lo[a] = static_cast<long>(std::floor((box.min[a] - origin_[a]) / dp_ - 0.5)) - 1;
            hi[a] = static_cast<long>(std::ceil((box.max[a] - origin_[a]) / dp_ - 0.5)) + 1;
        }
    }

    double dp() const { return dp_; }
    const Vector& origin() const { return origin_; }
    int dimensions() const { return dims_; }

private:
    Vector origin_;
    double dp_;
    int dims_;
};

} // namespace sph
