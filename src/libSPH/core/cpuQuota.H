#pragma once
// The CPU cores a process may really use. OpenMP starts one thread per CPU
// in the affinity mask, but a container limited by a cgroup CPU quota (docker
// --cpus=2 on a 64-core host) shows every host CPU: 64 spinning threads on a
// 2-core quota make a run crawl. The solver therefore caps its thread count at
// the quota unless OMP_NUM_THREADS says otherwise.

#include <optional>
#include <string>

namespace sph
{

// Cores granted by the quota text of cgroup v2 cpu.max ("max 100000" or
// "200000 100000"), rounded up; empty when unlimited or unreadable.
std::optional<int> cpuQuotaFromCpuMax(const std::string& cpuMax);

// Cores granted by the cgroup (v2 cpu.max, else v1 cfs quota/period) of this
// process, rounded up; empty when unlimited or not found.
std::optional<int> cgroupCpuQuota();

// When OMP_NUM_THREADS is unset, lowers OpenMP's thread count to the cgroup
// quota. Returns a note for the log ("" when nothing was changed).
std::string capThreadsAtCpuQuota();

} // namespace sph
