// ThrustScratch, the reductions' kept temporary storage: a block in use is
// never handed out twice, a freed one serves the next request it holds,
// and repeated reductions through it give the right value without new
// blocks. Exit 77 (skipped) without a GPU.
#include "ThrustScratch.cuh"
#include "gpuTestDevice.cuh"

#include <cstdio>
#include <thrust/execution_policy.h>
#include <thrust/functional.h>
#include <thrust/iterator/counting_iterator.h>
#include <thrust/transform_reduce.h>

using namespace sph;

namespace
{

struct Square
{
    __host__ __device__ double operator()(int i) const { return double(i) * double(i); }
};

int failures = 0;

void expect(bool ok, const char* what)
{
    if (!ok)
    {
        std::printf("FAILED: %s\n", what);
        ++failures;
    }
}

} // namespace

int main()
{
    if (!gpuPresent())
    {
        return skippedTest;
    }
    {
        ThrustScratch s;
        char* a = s.allocate(1000);
        char* b = s.allocate(1000);
        expect(a != b, "two blocks in use are distinct");
        s.deallocate(a, 1000);
        char* c = s.allocate(800);
        expect(c == a, "a freed block serves a smaller request");
        char* d = s.allocate(5000);
        expect(d != a && d != b, "a larger request gets a block of its own");
        expect(s.blocks() == 3, "three blocks held");
        bool threw = false;
        try
        {
            s.deallocate(a + 1, 1);
        }
        catch (const FatalError&)
        {
            threw = true;
        }
        expect(threw, "a pointer it did not hand out is refused");
        s.deallocate(b, 1000);
        s.deallocate(c, 800);
        s.deallocate(d, 5000);
    }
    {
        ThrustScratch s;
        const int n = 1 << 20;
        const double exact = double(n - 1) * n * (2.0 * n - 1) / 6;
        std::size_t blocksAfterFirst = 0;
        for (int k = 0; k < 100; ++k)
        {
            const double sum = thrust::transform_reduce(thrust::cuda::par(s), thrust::counting_iterator<int>(0),
                                                        thrust::counting_iterator<int>(n), Square(), 0.0,
                                                        thrust::plus<double>());
            if (k == 0)
            {
                blocksAfterFirst = s.blocks();
            }
            if (std::abs(sum - exact) > 1e-12 * exact)
            {
                std::printf("reduction %d: %.17g against %.17g\n", k, sum, exact);
                ++failures;
                break;
            }
        }
        expect(blocksAfterFirst > 0, "the reduction took its storage from the scratch");
        expect(s.blocks() == blocksAfterFirst, "100 reductions, no new blocks after the first");
    }
    std::printf("%s\n", failures ? "gpuThrustScratch: FAILED" : "gpuThrustScratch: passed");
    return failures ? 1 : 0;
}
