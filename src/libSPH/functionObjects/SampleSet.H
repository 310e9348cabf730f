#pragma once
// One sampling line of a "sets" entry, in OpenFOAM's syntax:
//
//   sets
//   {
//       profile { type uniform; axis y; start (0.5 0 0); end (0.5 1 0); nPoints 21; }
//   }
//
// or the list form of OpenFOAM v1912 and later, "sets ( profile { ... } );".
// Only type uniform exists for now: nPoints points from start to end, both
// included. axis chooses the coordinate column(s) written before the values,
// as OpenFOAM does: x, y or z (that coordinate), xyz (all three) or distance
// (from start).
#include "Dictionary.H"
#include "Vector.H"

#include <string>
#include <vector>

namespace sph
{

class SampleSet
{
public:
    enum class Axis { x, y, z, xyz, distance };

    // Reads and checks one set; every error is a FatalIOError at its keyword.
    SampleSet(std::string name, const Dictionary& dict);

    // Every set of dict's "sets" entry (dictionary or list form), in order.
    // Set names must be unique (they name the files).
    static std::vector<SampleSet> readSets(const Dictionary& dict, const std::string& key = "sets");

    static const std::vector<std::string>& typeNames();
    static const std::vector<std::string>& axisNames();

    const std::string& name() const { return name_; }
    Axis axis() const { return axis_; }
    const Vector& start() const { return start_; }
    const Vector& end() const { return end_; }
    const std::vector<Vector>& points() const { return points_; }
    // Distance of point i from start along the line (the distance column).
    double distance(std::size_t i) const { return distance_[i]; }

    // Appends the coordinate column(s) of point i, as shortest exact text
    // separated by single spaces (no leading or trailing space).
    void appendCoordinate(std::string& line, std::size_t i) const;

private:
    std::string name_;
    Axis axis_ = Axis::distance;
    Vector start_, end_;
    std::vector<Vector> points_;
    std::vector<double> distance_;
};

} // namespace sph
