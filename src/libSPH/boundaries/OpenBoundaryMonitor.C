#include "OpenBoundaryMonitor.H"
#include "error.H"

#include <filesystem>
#include <iomanip>
#include <system_error>

namespace sph
{

OpenBoundaryMonitor::OpenBoundaryMonitor(const std::vector<std::string>& names,
                                         const std::vector<OpenBoundaryZone>& zones, const std::string& caseDir,
                                         const std::string& startTimeName)
    : names_(names), zones_(zones), path_(caseDir + "/postProcessing/openBoundaries/" + startTimeName + "/massFlow.dat")
{
}

// Opened at the first row, so that a dry run writes nothing.
void OpenBoundaryMonitor::open()
{
    const std::string dir = path_.substr(0, path_.rfind('/'));
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    file_.open(path_);
    if (!file_)
    {
        throw FatalError("Cannot write " + path_ + (ec ? ": " + ec.message() : std::string()));
    }
    file_ << "# Open boundaries: mass through each plane (inlets: into the fluid; outlets: out of it)\n"
          << "# columns: time, then per zone the cumulative mass [kg] and the mean mass flow [kg/s] since the "
             "previous row, then the particle count\n# time";
    for (std::size_t z = 0; z < names_.size(); ++z)
    {
        file_ << "  " << names_[z] << ":mass " << names_[z] << ":massFlow";
    }
    file_ << "  particles\n";
}

void OpenBoundaryMonitor::update(std::ostream& log, double t, const OpenBoundaryCounts& totals, std::size_t particles)
{
    if (first_)
    {
        // The first call sets the reference (the start of this run).
        last_ = totals;
        lastTime_ = t;
        first_ = false;
        return;
    }
    if (!file_.is_open())
    {
        open();
    }
    const double dt = t - lastTime_;
    log << "    open boundaries:";
    file_ << std::setprecision(10) << t;
    for (std::size_t z = 0; z < names_.size(); ++z)
    {
        const double dm = totals.massCrossed[z] - last_.massCrossed[z];
        const double rate = dt > 0 ? dm / dt : 0;
        log << (z ? "," : "") << ' ' << (zones_[z].type == OpenBoundaryType::inlet ? "in " : "out ") << names_[z] << ' '
            << std::setprecision(4) << rate << " kg/s (" << totals.created[z] - last_.created[z] << " created, "
            << totals.removed[z] - last_.removed[z] << " removed)";
        file_ << ' ' << std::setprecision(10) << totals.massCrossed[z] << ' ' << rate;
    }
    log << "; " << particles << " particles\n";
    file_ << ' ' << particles << '\n';
    file_.flush();
    last_ = totals;
    lastTime_ = t;
}

} // namespace sph
