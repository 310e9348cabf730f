#include "timeSelection.H"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace sph
{

bool isTimeName(const std::string& name, double& value)
{
    // Decimal numbers only: no leading '.' (a hidden directory such as ".5")
    // and no hexadecimal ("0x10", which strtod would read as 16).
    if (name.empty() || !(std::isdigit(static_cast<unsigned char>(name[0])) || name[0] == '-')
        || name.find_first_of("xX") != std::string::npos)
    {
        return false;
    }
    char* end = nullptr;
    value = std::strtod(name.c_str(), &end);
    return end && *end == '\0' && std::isfinite(value);
}

std::vector<TimeDir> listTimes(const std::string& caseDir)
{
    std::vector<TimeDir> times;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(caseDir, ec))
    {
        double v;
        const std::string name = e.path().filename().string();
        if (e.is_directory() && isTimeName(name, v))
        {
            times.push_back({v, name});
        }
    }
    std::sort(times.begin(), times.end(), [](const TimeDir& a, const TimeDir& b) { return a.value < b.value; });
    return times;
}

static std::string trim(const std::string& s)
{
    const auto first = s.find_first_not_of(" \t");
    return first == std::string::npos ? "" : s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

static double parseValue(const std::string& text, const std::string& spec)
{
    // Blanks around a value are allowed ("0.1, 12"), not inside it ("1 2").
    const std::string s = trim(text);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || !end || *end != '\0' || std::isnan(v))
    {
        throw std::invalid_argument("'" + s + "' in time selection '" + spec + "' is not a number");
    }
    return v;
}

std::vector<TimeDir> selectTimes(const std::vector<TimeDir>& times, const std::string& spec)
{
    if (spec.empty())
    {
        return times;
    }
    struct Range { double lo, hi; };
    std::vector<Range> ranges;
    std::stringstream ss(spec);
    for (std::string item; std::getline(ss, item, ',');)
    {
        item = trim(item);
        if (item.empty())
        {
            continue;
        }
        const auto colon = item.find(':');
        if (colon == std::string::npos)
        {
            const double v = parseValue(item, spec);
            ranges.push_back({v, v});
        }
        else
        {
            const std::string a = trim(item.substr(0, colon)), b = trim(item.substr(colon + 1));
            ranges.push_back({a.empty() ? -HUGE_VAL : parseValue(a, spec), b.empty() ? HUGE_VAL : parseValue(b, spec)});
        }
    }
    if (ranges.empty())
    {
        throw std::invalid_argument("time selection '" + spec + "' has no values or ranges");
    }
    std::vector<TimeDir> out;
    for (const TimeDir& t : times)
    {
        // Relative only: with an absolute floor, "0" would also select 1e-10.
        const double tol = 1e-9 * std::abs(t.value);
        for (const Range& r : ranges)
        {
            if (t.value >= r.lo - tol && t.value <= r.hi + tol)
            {
                out.push_back(t);
                break;
            }
        }
    }
    return out;
}

std::string timeNameList(const std::vector<TimeDir>& times)
{
    std::string names;
    for (const auto& t : times)
    {
        names += (names.empty() ? "" : " ") + t.name;
    }
    return names;
}

} // namespace sph
