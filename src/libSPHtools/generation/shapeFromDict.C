#include "generation/shapeFromDict.H"
#include "geometry/BoxShape.H"
#include "geometry/CylinderShape.H"
#include "geometry/IntersectionShape.H"
#include "geometry/PolygonShape.H"
#include "geometry/SphereShape.H"
#include "geometry/SubtractionShape.H"
#include "geometry/UnionShape.H"

#include <stdexcept>

namespace sph
{

const std::vector<std::string>& shapeTypeNames()
{
    static const std::vector<std::string> names{"box",     "sphere",       "circle",     "cylinder",
                                                "polygon", "union",        "subtraction", "intersection"};
    return names;
}

static std::vector<ShapePtr> shapeList(const Dictionary& dict, const std::string& key, int dimensions)
{
    std::vector<ShapePtr> shapes;
    for (const Dictionary& d : dict.getDictList(key))
    {
        shapes.push_back(shapeFromDict(d, dimensions));
    }
    if (shapes.empty())
    {
        dict.fatal(key, "The list '" + key + "' of dictionary " + dict.name() + " holds no shapes");
    }
    return shapes;
}

static ShapePtr build(const Dictionary& dict, const std::string& type, int dimensions)
{
    auto positive = [](const double& v) { return v > 0; };
    if (type == "box")
    {
        return std::make_shared<BoxShape>(dict.get<Vector>("min"), dict.get<Vector>("max"), dimensions);
    }
    if (type == "sphere" || type == "circle")
    {
        return std::make_shared<SphereShape>(dict.get<Vector>("centre"),
                                             dict.getCheck<double>("radius", positive, "positive"), dimensions);
    }
    if (type == "cylinder")
    {
        return std::make_shared<CylinderShape>(dict.get<Vector>("point1"), dict.get<Vector>("point2"),
                                               dict.getCheck<double>("radius", positive, "positive"),
                                               dimensions);
    }
    if (type == "polygon")
    {
        const double zMin = dict.getOrDefault<double>("zMin", 0);
        const double zMax = dict.getOrDefault<double>("zMax", dimensions == 2 ? 0 : zMin);
        if (dimensions == 3 && !(zMax > zMin))
        {
            dict.fatal(dict.found("zMax") ? "zMax" : "zMin",
                       "A 3-D polygon is extruded over [zMin, zMax]: give zMax > zMin");
        }
        return std::make_shared<PolygonShape>(dict.get<std::vector<Vector>>("points"), zMin, zMax, dimensions);
    }
    if (type == "union")
    {
        return std::make_shared<UnionShape>(shapeList(dict, "shapes", dimensions));
    }
    if (type == "intersection")
    {
        return std::make_shared<IntersectionShape>(shapeList(dict, "shapes", dimensions));
    }
    // subtraction
    return std::make_shared<SubtractionShape>(shapeFromDict(dict.subDict("base"), dimensions),
                                              shapeList(dict, "subtract", dimensions));
}

ShapePtr shapeFromDict(const Dictionary& dict, int dimensions)
{
    const std::string type = dict.getChoice("type", shapeTypeNames());
    try
    {
        return build(dict, type, dimensions);
    }
    catch (const std::invalid_argument& e)
    {
        // The geometry classes know what is wrong; the dictionary knows where.
        dict.fatal("type", "Invalid " + type + " in dictionary " + dict.name() + ": " + e.what());
    }
}

} // namespace sph
