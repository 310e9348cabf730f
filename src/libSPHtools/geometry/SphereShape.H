#pragma once
// A ball |p - centre| <= radius: a disc in the x-y plane in 2-D.
#include "geometry/Shape.H"

namespace sph
{

class SphereShape : public Shape
{
public:
    // Throws std::invalid_argument for radius <= 0 or a non-finite centre.
    SphereShape(const Vector& centre, double radius, int dimensions);

    bool inside(const Vector& p) const override;
    BoundBox bounds() const override;
    int dimensions() const override { return dimensions_; }

    const Vector& centre() const { return centre_; }
    double radius() const { return radius_; }

private:
    Vector centre_;
    double radius_;
    int dimensions_;
    double tol_;
};

} // namespace sph
