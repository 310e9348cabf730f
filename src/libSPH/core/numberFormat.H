#pragma once
// Number to text. precision 0 means the shortest text that reads back to
// exactly the same double (std::to_chars), which makes ascii round trips exact.
#include <string>

namespace sph
{

std::string formatScalar(double v, int precision = 0);
void appendScalar(std::string& out, double v, int precision = 0);
void appendInteger(std::string& out, long v);

// OpenFOAM-style time name: general format with timePrecision significant
// digits ("0", "0.05", "1e-05", "12.5").
std::string timeName(double t, int timePrecision);

// The name of time t where the last name written, previousName, belongs to
// the earlier time previousTime: when timePrecision digits cannot tell the
// two apart, the precision is raised until they can (as OpenFOAM's Time
// does), and timePrecision comes back raised. Equal times keep their name.
std::string distinctTimeName(double t, double previousTime, const std::string& previousName, int& timePrecision);

} // namespace sph
