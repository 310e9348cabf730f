#pragma once
// A region of space for particle generation: a generator lays a lattice over
// bounds() and keeps the points for which inside() is true.
//
// Boundary rule: shapes are closed sets. A point on a face, edge or vertex is
// inside, and so is one within a tolerance of 1e-9 times the shape's size
// (its diagonal or radius) outside it. Lattice points that fall exactly on a
// face, often one rounding error away from it, are then kept whichever way
// the rounding went, and two shapes that share a face both contain the
// points on it (SubtractionShape says how walls avoid duplicating them).
//
// 2-D shapes (dimensions() == 2) ignore z in inside() and report z in [0, 0]
// in bounds(): 2-D lattices lie in the plane z = 0.
//
// Shapes are immutable and shared through ShapePtr, so composites can hold
// the same shape more than once and nothing needs cloning.
#include "geometry/BoundBox.H"

#include <memory>
#include <string>
#include <vector>

namespace sph
{

class Shape;
using ShapePtr = std::shared_ptr<const Shape>;

class Shape
{
public:
    virtual ~Shape() = default;

    // Closed-set membership with the tolerance described above.
    virtual bool inside(const Vector& p) const = 0;

    // A box enclosing every point for which inside() is true (up to the
    // tolerance); exact for the primitive shapes.
    virtual BoundBox bounds() const = 0;

    // 2 or 3.
    virtual int dimensions() const = 0;

    // Relative tolerance of the boundary rule.
    static constexpr double relativeTolerance = 1e-9;

protected:
    // Returns dimensions, or throws std::invalid_argument naming shapeName.
    static int checkedDimensions(int dimensions, const std::string& shapeName);

    // Throws std::invalid_argument unless every component of v is finite.
    static void checkFinite(const Vector& v, const std::string& what, const std::string& shapeName);

    // The dimensions shared by all the shapes. Throws std::invalid_argument
    // for an empty list, a null entry or a mix of 2-D and 3-D shapes.
    static int commonDimensions(const std::vector<ShapePtr>& shapes, const std::string& shapeName);

    // For messages: a value or point written compactly.
    static std::string str(double v);
    static std::string str(const Vector& v);
};

} // namespace sph
