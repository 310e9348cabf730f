#include "SampleSet.H"
#include "error.H"
#include "numberFormat.H"

#include <algorithm>

namespace sph
{

const std::vector<std::string>& SampleSet::typeNames()
{
    static const std::vector<std::string> n{"uniform"};
    return n;
}

const std::vector<std::string>& SampleSet::axisNames()
{
    // In the order of the Axis enumeration.
    static const std::vector<std::string> n{"x", "y", "z", "xyz", "distance"};
    return n;
}

SampleSet::SampleSet(std::string name, const Dictionary& dict) : name_(std::move(name))
{
    dict.getChoice("type", typeNames());
    const std::string axis = dict.getChoice("axis", axisNames());
    axis_ = static_cast<Axis>(std::find(axisNames().begin(), axisNames().end(), axis) - axisNames().begin());
    start_ = dict.get<Vector>("start");
    end_ = dict.get<Vector>("end");
    const int n = dict.getCheck<int>("nPoints", [](const int& v) { return v >= 1; }, "at least 1");

    points_.reserve(static_cast<std::size_t>(n));
    points_.push_back(start_);
    for (int i = 1; i < n; ++i)
    {
        // (start (n-1-i) + end i)/(n-1): one rounding after products that are
        // mostly exact, so a line from 0 to 1 in 10 steps gives 0.3, not
        // 0.30000000000000004, in the files; the last point is end itself.
        const double wa = n - 1 - i, wb = i, d = n - 1;
        points_.push_back(i == n - 1 ? end_ : (wa * start_ + wb * end_) / d);
    }
    // Along the line, i |end - start|/(n-1): what |x_i - start| is without
    // the round-off of the points' coordinates.
    const double length = mag(end_ - start_);
    for (int i = 0; i < n; ++i)
    {
        distance_.push_back(i == n - 1 ? length : (i * length) / std::max(1, n - 1));
    }
}

std::vector<SampleSet> SampleSet::readSets(const Dictionary& dict, const std::string& key)
{
    std::vector<SampleSet> sets;
    const auto add = [&](const std::string& name, const Dictionary& d, const std::string& file, int line) {
        // The name becomes part of file names: no folders, nothing hidden.
        if (name.empty() || name.find('/') != std::string::npos || name[0] == '.')
        {
            throw FatalIOError("Set name '" + name + "' in " + key + " of dictionary " + dict.name()
                                   + " cannot be used as a file name",
                               file, line, key);
        }
        for (const auto& s : sets)
        {
            if (s.name() == name)
            {
                throw FatalIOError("Set '" + name + "' appears twice in " + key + " of dictionary " + dict.name()
                                       + ": its files would overwrite each other",
                                   file, line, key);
            }
        }
        sets.emplace_back(name, d);
    };

    const Entry& e = dict.lookupEntry(key);
    if (e.isDict())
    {
        for (const Entry& s : e.dict().entries())
        {
            if (!s.isDict())
            {
                e.dict().fatal(s.keyword(), "Entry '" + s.keyword() + "' in " + key + " of dictionary " + dict.name()
                                                + " must be a set dictionary { type uniform; ... }");
            }
            e.dict().markUsed(s.keyword());
            add(s.keyword(), s.dict(), s.fileName(), s.line());
        }
    }
    else
    {
        const std::vector<Dictionary> list = dict.getDictList(key);
        const std::string prefix = dict.name() + ".";
        for (std::size_t i = 0; i < list.size(); ++i)
        {
            const Dictionary& d = list[i];
            // getDictList names an item "<dict>.<name>", or "<dict>.<key>[i]"
            // when the list gives it none: a set needs a name for its files.
            std::string name = d.name().compare(0, prefix.size(), prefix) == 0 ? d.name().substr(prefix.size()) : d.name();
            if (name == key + "[" + std::to_string(i) + "]")
            {
                throw FatalIOError("Set " + std::to_string(i) + " of the list " + key + " in dictionary " + dict.name()
                                       + " has no name: write ( name { type uniform; ... } )",
                                   d.fileName(), d.startLine(), key);
            }
            add(name, d, d.fileName(), d.startLine());
        }
    }
    if (sets.empty())
    {
        dict.fatal(key, "Entry '" + key + "' in dictionary " + dict.name() + " holds no set");
    }
    return sets;
}

void SampleSet::appendCoordinate(std::string& line, std::size_t i) const
{
    const Vector& p = points_[i];
    switch (axis_)
    {
    case Axis::x: appendScalar(line, p.x); break;
    case Axis::y: appendScalar(line, p.y); break;
    case Axis::z: appendScalar(line, p.z); break;
    case Axis::xyz:
        appendScalar(line, p.x);
        line += ' ';
        appendScalar(line, p.y);
        line += ' ';
        appendScalar(line, p.z);
        break;
    case Axis::distance: appendScalar(line, distance_[i]); break;
    }
}

} // namespace sph
