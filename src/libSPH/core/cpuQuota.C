#include "cpuQuota.H"

#include <cstdlib>
#include <fstream>
#include <sstream>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace sph
{

namespace
{

std::optional<int> roundUpCores(long long quota, long long period)
{
    if (quota <= 0 || period <= 0)
    {
        return std::nullopt;
    }
    return static_cast<int>((quota + period - 1) / period);
}

bool readFile(const char* path, std::string& text)
{
    std::ifstream is(path);
    if (!is)
    {
        return false;
    }
    std::getline(is, text);
    return true;
}

} // namespace

std::optional<int> cpuQuotaFromCpuMax(const std::string& cpuMax)
{
    std::istringstream is(cpuMax);
    std::string quota;
    long long period = 0;
    if (!(is >> quota >> period) || quota == "max")
    {
        return std::nullopt;
    }
    try
    {
        std::size_t used = 0;
        const long long q = std::stoll(quota, &used);
        if (used != quota.size())
        {
            return std::nullopt;
        }
        return roundUpCores(q, period);
    }
    catch (const std::exception&)
    {
        return std::nullopt;
    }
}

std::optional<int> cgroupCpuQuota()
{
    std::string text;
    if (readFile("/sys/fs/cgroup/cpu.max", text))
    {
        return cpuQuotaFromCpuMax(text);
    }
    std::string quota, period;
    if (readFile("/sys/fs/cgroup/cpu/cpu.cfs_quota_us", quota)
     && readFile("/sys/fs/cgroup/cpu/cpu.cfs_period_us", period))
    {
        return cpuQuotaFromCpuMax(quota + ' ' + period);
    }
    return std::nullopt;
}

std::string capThreadsAtCpuQuota()
{
#ifdef _OPENMP
    if (std::getenv("OMP_NUM_THREADS"))
    {
        return "";
    }
    const auto quota = cgroupCpuQuota();
    if (quota && *quota < omp_get_max_threads())
    {
        omp_set_num_threads(*quota);
        return "capped at the cgroup CPU quota; set OMP_NUM_THREADS to override";
    }
#endif
    return "";
}

} // namespace sph
