#include "geometry/Shape.H"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sph
{

int Shape::checkedDimensions(int dimensions, const std::string& shapeName)
{
    if (dimensions != 2 && dimensions != 3)
    {
        throw std::invalid_argument
        (
            shapeName + ": dimensions = " + std::to_string(dimensions) + " (must be 2 or 3)"
        );
    }
    return dimensions;
}


void Shape::checkFinite(const Vector& v, const std::string& what, const std::string& shapeName)
{
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
    {
        throw std::invalid_argument(shapeName + ": " + what + " = " + str(v) + " is not finite");
    }
}


int Shape::commonDimensions(const std::vector<ShapePtr>& shapes, const std::string& shapeName)
{
    if (shapes.empty())
    {
        throw std::invalid_argument(shapeName + ": needs at least one shape");
    }
    int dims = 0;
    for (std::size_t i = 0; i < shapes.size(); ++i)
    {
        if (!shapes[i])
        {
            throw std::invalid_argument(shapeName + ": shape " + std::to_string(i) + " is null");
        }
        if (dims == 0)
        {
            dims = shapes[i]->dimensions();
        }
        else if (shapes[i]->dimensions() != dims)
        {
            // A 2-D shape ignores z, a 3-D one does not: combining them would
            // depend on the z of the lattice, which is never what was meant.
            throw std::invalid_argument
            (
                shapeName + ": shape " + std::to_string(i) + " is "
              + std::to_string(shapes[i]->dimensions()) + "-D but shape 0 is "
              + std::to_string(dims) + "-D"
            );
        }
    }
    return dims;
}


std::string Shape::str(double v)
{
    // 12 digits: enough to tell 0.1 from 0.1000001, without the 17-digit
    // noise of 0.10000000000000001.
    std::ostringstream os;
    os.precision(12);
    os << v;
    return os.str();
}


std::string Shape::str(const Vector& v)
{
    return "(" + str(v.x) + " " + str(v.y) + " " + str(v.z) + ")";
}

} // namespace sph
