#pragma once
// The kernels of one combination, and the list entries that make them.
#include "CudaEvaluator.cuh"
#include "DeviceArray.cuh"
#include "ParticleInteractions.H"

namespace sph
{

inline constexpr int interactionBlock = 128;

inline int blocksFor(int n, int block) { return (n + block - 1) / block; }

template<class F>
__global__ void wallStateKernel(NeighbourGrid grid, RateInputs in, PhaseTable phases, RateCoefficients k,
                                WallOutputs out)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < in.n)
    {
        wallStateOf<F>(i, grid, in, phases, k, out);
    }
}

template<class F>
__global__ void ratesKernel(NeighbourGrid grid, RateInputs in, PhaseTable phases, RateCoefficients k, RateOutputs out)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < in.n)
    {
        particleRatesOf<F>(i, grid, in, phases, k, out);
    }
}

template<class K>
__global__ void pilotDensityKernel(NeighbourGrid grid, RateInputs in, double h0, double* rhoHat)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < in.n)
    {
        rhoHat[i] = pilotDensityOf<K>(i, grid, in, h0);
    }
}

template<class K>
__global__ void shiftingGradientKernel(NeighbourGrid grid, RateInputs in, double hMax, Vector* gradC, double* divR,
                                       Vector* normal)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < in.n)
    {
        const ShiftingGradient s = shiftingGradientOf<K>(i, grid, in, hMax, normal != nullptr);
        gradC[i] = s.gradC;
        divR[i] = s.divR;
        if (normal)
        {
            normal[i] = s.normal;
        }
    }
}

template<class F>
class CudaEvaluatorImpl final : public CudaEvaluator
{
    using K = typename F::Kernel;

public:
    FeatureKey key() const override { return featureKeyOf<F>(); }

    void wallState(const NeighbourGrid& grid, const RateInputs& in, const PhaseTable& phases,
                   const RateCoefficients& k, const WallOutputs& out) const override
    {
        if constexpr (F::boundary == BoundaryChoice::noSlip)
        {
            wallStateKernel<F><<<blocksFor(in.n, interactionBlock), interactionBlock>>>(grid, in, phases, k, out);
            cudaCheck(cudaGetLastError(), "wall state kernel");
        }
        else
        {
            (void)grid, (void)in, (void)phases, (void)k, (void)out;
        }
    }

    void rates(const NeighbourGrid& grid, const RateInputs& in, const PhaseTable& phases, const RateCoefficients& k,
               const RateOutputs& out) const override
    {
        ratesKernel<F><<<blocksFor(in.n, interactionBlock), interactionBlock>>>(grid, in, phases, k, out);
        cudaCheck(cudaGetLastError(), "interaction kernel");
    }

    void pilotDensity(const NeighbourGrid& grid, const RateInputs& in, double h0, double* rhoHat) const override
    {
        pilotDensityKernel<K><<<blocksFor(in.n, interactionBlock), interactionBlock>>>(grid, in, h0, rhoHat);
        cudaCheck(cudaGetLastError(), "pilot density kernel");
    }

    void shiftingGradient(const NeighbourGrid& grid, const RateInputs& in, double hMax, Vector* gradC, double* divR,
                          Vector* normal) const override
    {
        shiftingGradientKernel<K><<<blocksFor(in.n, interactionBlock), interactionBlock>>>(grid, in, hMax, gradC,
                                                                                           divR, normal);
        cudaCheck(cudaGetLastError(), "shifting gradient kernel");
    }
};

template<class F>
std::unique_ptr<CudaEvaluator> makeCudaEvaluatorFor()
{
    return std::make_unique<CudaEvaluatorImpl<F>>();
}

template<int Dim, KernelChoice K, std::size_t... I>
void addCudaEvaluators(std::vector<CudaEvaluatorEntry>& list, std::index_sequence<I...>)
{
    (list.push_back({featureKeyOf<FeaturesAt<Dim, K, I>>(), &makeCudaEvaluatorFor<FeaturesAt<Dim, K, I>>}), ...);
}

} // namespace sph
