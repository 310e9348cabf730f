#include "RunMonitor.H"

#include <cmath>
#include <cstdio>
#include <string>

namespace sph
{

RunMonitor::RunMonitor(double startTime, double endTime, std::size_t nParticles, double intervalSeconds)
    : start_(startTime), end_(endTime), n_(nParticles), interval_(intervalSeconds), t0_(Clock::now()), last_(t0_)
{
}

double RunMonitor::elapsed() const
{
    return std::chrono::duration<double>(Clock::now() - t0_).count();
}

double RunMonitor::throughput(long steps) const
{
    const double e = elapsed();
    return e > 0 ? static_cast<double>(steps) * static_cast<double>(n_) / e : 0;
}

std::string formatDuration(double s)
{
    char buf[64];
    if (!std::isfinite(s))
    {
        return "unknown";
    }
    if (s >= 3600)
    {
        std::snprintf(buf, sizeof buf, "%d h %02d min", static_cast<int>(s / 3600), static_cast<int>(std::fmod(s, 3600) / 60));
    }
    else if (s >= 60)
    {
        std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s / 60), static_cast<int>(std::fmod(s, 60)));
    }
    else
    {
        std::snprintf(buf, sizeof buf, "%.1f s", s);
    }
    return buf;
}

bool RunMonitor::update(std::ostream& os, double time, long steps)
{
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_).count() < interval_)
    {
        return false;
    }
    last_ = now;
    const double done = end_ > start_ ? (time - start_) / (end_ - start_) : 1;
    const double e = elapsed();
    const double left = done > 0 ? e * (1 - done) / done : NAN;
    char buf[256];
    std::snprintf(buf, sizeof buf, "Progress: %5.1f %%  elapsed %s, about %s left, %.3g particle-steps/s\n",
                  100 * done, formatDuration(e).c_str(), formatDuration(left).c_str(), throughput(steps));
    os << buf << std::flush;
    return true;
}

void RunMonitor::printSummary(std::ostream& os, long steps) const
{
    char buf[256];
    std::snprintf(buf, sizeof buf, "Steps: %ld, particles: %zu, wall time %s (%.3f s), %.4g particle-steps/s\n", steps, n_,
                  formatDuration(elapsed()).c_str(), elapsed(), throughput(steps));
    os << buf;
}

} // namespace sph
