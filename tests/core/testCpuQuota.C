#include "cpuQuota.H"

#include <gtest/gtest.h>

using sph::cpuQuotaFromCpuMax;

TEST(CpuQuota, UnlimitedOrUnreadableGivesNothing)
{
    EXPECT_FALSE(cpuQuotaFromCpuMax("max 100000"));
    EXPECT_FALSE(cpuQuotaFromCpuMax(""));
    EXPECT_FALSE(cpuQuotaFromCpuMax("garbage"));
    EXPECT_FALSE(cpuQuotaFromCpuMax("200000x 100000"));
    EXPECT_FALSE(cpuQuotaFromCpuMax("-1 100000"));   // cgroup v1 'no quota'
    EXPECT_FALSE(cpuQuotaFromCpuMax("200000 0"));
}

TEST(CpuQuota, WholeAndFractionalQuotasRoundUp)
{
    EXPECT_EQ(cpuQuotaFromCpuMax("200000 100000"), 2);
    EXPECT_EQ(cpuQuotaFromCpuMax("150000 100000"), 2);
    EXPECT_EQ(cpuQuotaFromCpuMax("50000 100000"), 1);
    EXPECT_EQ(cpuQuotaFromCpuMax("1600000 100000\n"), 16);
}
