// One physics source: the kernel and equation-of-state functions evaluated
// by a CUDA kernel must give what the host gives (double precision: to
// round-off; float: to float precision). Exit 77 (skipped) without a GPU.
#include "CubicSplineKernel.H"
#include "TaitEquationOfState.H"
#include "WendlandC2Kernel.H"
#include "WendlandC4Kernel.H"
#include "gpuTestDevice.cuh"

#include <cmath>
#include <cstdio>
#include <cuda_runtime.h>
#include <vector>

using namespace sph;

namespace
{

constexpr int nValues = 4096;
constexpr int nQuantities = 8;

template<class Real>
__host__ __device__ void evaluate(int i, Real h, const TaitEquationOfState& eos, Real* out)
{
    const Real r = Real(2.2) * h * Real(i) / Real(nValues);
    out[0] = WendlandC2Kernel<2, Real>::W(r, h);
    out[1] = WendlandC2Kernel<3, Real>::gradFactor(r, h);
    out[2] = CubicSplineKernel<2, Real>::W(r, h);
    out[3] = CubicSplineKernel<3, Real>::gradFactor(r, h);
    const double rho = eos.rho0 * (0.98 + 0.04 * double(i) / nValues);
    out[4] = Real(eos.pressure(rho));
    out[5] = Real(eos.density(eos.pressure(rho)));
    out[6] = WendlandC4Kernel<2, Real>::W(r, h);
    out[7] = WendlandC4Kernel<3, Real>::gradFactor(r, h);
}

template<class Real>
__global__ void evaluateAll(Real h, TaitEquationOfState eos, Real* out)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < nValues)
    {
        evaluate<Real>(i, h, eos, out + nQuantities * i);
    }
}

template<class Real>
int compare(const char* name, double tolerance)
{
    const Real h = Real(0.013);
    const TaitEquationOfState eos(1000, 7, TaitEquationOfState::bFromSoundSpeed(20, 1000, 7));
    std::vector<Real> host(nValues * nQuantities), device(nValues * nQuantities);
    for (int i = 0; i < nValues; ++i)
    {
        evaluate<Real>(i, h, eos, host.data() + nQuantities * i);
    }
    Real* d = nullptr;
    if (cudaMalloc(&d, device.size() * sizeof(Real)) != cudaSuccess)
    {
        std::printf("cudaMalloc failed\n");
        return 1;
    }
    evaluateAll<Real><<<(nValues + 255) / 256, 256>>>(h, eos, d);
    const cudaError_t err = cudaMemcpy(device.data(), d, device.size() * sizeof(Real), cudaMemcpyDeviceToHost);
    cudaFree(d);
    if (err != cudaSuccess)
    {
        std::printf("kernel failed: %s\n", cudaGetErrorString(err));
        return 1;
    }
    // Differences relative to each quantity's own scale (its largest value):
    // p = B[(rho/rho0)^7 - 1] is near zero at rho0, where a relative error
    // per value would measure the cancellation, not the device.
    double worst = 0;
    for (int q = 0; q < nQuantities; ++q)
    {
        double scale = 0, diff = 0;
        for (int i = 0; i < nValues; ++i)
        {
            const std::size_t k = std::size_t(nQuantities) * i + q;
            scale = std::fmax(scale, std::fabs(double(host[k])));
            diff = std::fmax(diff, std::fabs(double(host[k]) - double(device[k])));
        }
        worst = std::fmax(worst, diff / std::fmax(scale, 1e-300));
    }
    std::printf("%-8s %d values x %d quantities: largest host/device difference relative to each quantity's scale %.3e (tolerance %.1e) %s\n",
                name, nValues, nQuantities, worst, tolerance, worst <= tolerance ? "ok" : "FAILED");
    return worst <= tolerance ? 0 : 1;
}

} // namespace

int main()
{
    if (!gpuPresent())
    {
        return skippedTest;
    }
    // Device and host may contract a*b+c into FMA differently: round-off only.
    const int failures = compare<double>("double", 1e-13) + compare<float>("float", 1e-5);
    std::printf("%d passed, %d failed\n", 2 - failures, failures);
    return failures ? 1 : 0;
}
