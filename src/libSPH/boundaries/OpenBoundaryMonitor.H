#pragma once
// The log and monitor file of the open boundaries: the mass flow through
// each zone's plane (inlets into the fluid, outlets out of it) between two
// log lines, the particles created and removed, and the particle count, in
// the log and in postProcessing/openBoundaries/<startTime>/massFlow.dat
// (one row per log line, appended as the run goes, like OpenFOAM's
// function objects' .dat files).
#include "OpenBoundaries.H"

#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace sph
{

class OpenBoundaryMonitor
{
public:
    OpenBoundaryMonitor(const std::vector<std::string>& names, const std::vector<OpenBoundaryZone>& zones,
                        const std::string& caseDir, const std::string& startTimeName);

    // A log line and a row of the file at time t.
    void update(std::ostream& log, double t, const OpenBoundaryCounts& totals, std::size_t particles);

private:
    void open();

    std::vector<std::string> names_;
    std::vector<OpenBoundaryZone> zones_;
    std::string path_;
    std::ofstream file_;
    double lastTime_ = 0;
    bool first_ = true;
    OpenBoundaryCounts last_;
};

} // namespace sph
