#include "numberFormat.H"

#include <charconv>
#include <cmath>
#include <sstream>

namespace sph
{

void appendScalar(std::string& out, double v, int precision)
{
    char buf[64];
    const auto r = precision > 0
        ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision)
        : std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

std::string formatScalar(double v, int precision)
{
    std::string s;
    appendScalar(s, v, precision);
    return s;
}

void appendInteger(std::string& out, long v)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

std::string timeName(double t, int timePrecision)
{
    std::ostringstream os;
    os.precision(timePrecision);
    // Avoid "-0" and round-off such as 1e-17 for a time that is zero.
    if (std::abs(t) < 1e-15)
    {
        t = 0;
    }
    os << t;
    return os.str();
}

std::string distinctTimeName(double t, double previousTime, const std::string& previousName, int& timePrecision)
{
    std::string name = timeName(t, timePrecision);
    while (t != previousTime && name == previousName && timePrecision < 17)
    {
        name = timeName(t, ++timePrecision);
    }
    return name;
}

} // namespace sph
