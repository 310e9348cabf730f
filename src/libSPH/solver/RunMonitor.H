#pragma once
// The run's log beyond "Time = ...": progress in percent, speed and the
// estimated time left, at a fixed wall-clock interval.
#include <chrono>
#include <ostream>

namespace sph
{

class RunMonitor
{
public:
    RunMonitor(double startTime, double endTime, std::size_t nParticles, double intervalSeconds);

    // Prints a progress line when the interval has passed; true if it did.
    bool update(std::ostream& os, double time, long steps);

    double elapsed() const;
    // Particle-steps per second since the start.
    double throughput(long steps) const;
    void printSummary(std::ostream& os, long steps) const;

private:
    using Clock = std::chrono::steady_clock;
    double start_, end_;
    std::size_t n_;
    double interval_;
    Clock::time_point t0_, last_;
};

// Seconds as "1 h 02 min", "3 min 20 s", "12.3 s".
std::string formatDuration(double seconds);

} // namespace sph
