#pragma once
// Time directories of a case: listing (numeric names only, so hidden
// temporary directories are never picked up) and selection by -time,
// -latestTime and -noZero.
#include <string>
#include <vector>

namespace sph
{

struct TimeDir
{
    double value;
    std::string name;
};

// Sorted by value; names that are not numbers are skipped.
std::vector<TimeDir> listTimes(const std::string& caseDir);

// "0.1,0.5:1,2:" style list of values and ranges; "" selects all.
// Throws std::invalid_argument on malformed text.
std::vector<TimeDir> selectTimes(const std::vector<TimeDir>& times, const std::string& spec);

bool isTimeName(const std::string& name, double& value);

// The names, space-separated ("0 0.1 0.2"), for messages.
std::string timeNameList(const std::vector<TimeDir>& times);

} // namespace sph
