#pragma once
// An axis-aligned box: the extent of a Shape, from which particle generation
// lays out its lattice. 2-D shapes report z in [0, 0].
#include "core/Vector.H"

#include <algorithm>
#include <limits>

namespace sph
{

struct BoundBox
{
    // Default-constructed boxes are empty (min > max) so that growing one
    // with add() or united() starts from nothing.
    Vector min{ std::numeric_limits<double>::infinity(),
                std::numeric_limits<double>::infinity(),
                std::numeric_limits<double>::infinity()};
    Vector max{-std::numeric_limits<double>::infinity(),
               -std::numeric_limits<double>::infinity(),
               -std::numeric_limits<double>::infinity()};

    // True when min <= max in every component (a flat box, as in 2-D, is
    // valid).
    bool valid() const
    {
        return min.x <= max.x && min.y <= max.y && min.z <= max.z;
    }

    // Closed test, widened by tol on every side.
    bool contains(const Vector& p, double tol = 0) const
    {
        return p.x >= min.x - tol && p.x <= max.x + tol
            && p.y >= min.y - tol && p.y <= max.y + tol
            && p.z >= min.z - tol && p.z <= max.z + tol;
    }

    // max - min; meaningless (negative) for an invalid box.
    Vector span() const { return max - min; }

    Vector centre() const { return 0.5 * (min + max); }

    void add(const Vector& p)
    {
        for (int i = 0; i < 3; ++i)
        {
            min[i] = std::min(min[i], p[i]);
            max[i] = std::max(max[i], p[i]);
        }
    }

    static BoundBox united(const BoundBox& a, const BoundBox& b)
    {
        if (!a.valid()) return b;
        if (!b.valid()) return a;
        BoundBox u = a;
        u.add(b.min);
        u.add(b.max);
        return u;
    }

    // May be invalid (empty) when the boxes do not overlap.
    static BoundBox intersected(const BoundBox& a, const BoundBox& b)
    {
        BoundBox r;
        for (int i = 0; i < 3; ++i)
        {
            r.min[i] = std::max(a.min[i], b.min[i]);
            r.max[i] = std::min(a.max[i], b.max[i]);
        }
        return r;
    }
};

} // namespace sph
