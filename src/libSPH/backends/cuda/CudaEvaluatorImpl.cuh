#pragma once
// The kernels of one combination, and the list entries that make them.
#include "CudaEvaluator.cuh"
#include "DeviceArray.cuh"
#include "OpenBoundaryState.H"
#include "ParticleInteractions.H"

#include <type_traits>

namespace sph
{

inline constexpr int interactionBlock = 128;

// Blocks of the rates kernel each multiprocessor must hold: a cap on its
// registers, for more warps to hide the latency of the neighbour gathers
// (doc/performance.md, "Profile of the 3-D interaction kernel": 6 took the
// float 3-D kernel from 96 to 80 registers and its dam break 5 % faster;
// the 2-D kernels stay near 80 either way). 0: the compiler's choice.
#ifndef SPH_FLOAT_RATES_MIN_BLOCKS
#define SPH_FLOAT_RATES_MIN_BLOCKS 6
#endif
#ifndef SPH_DOUBLE_RATES_MIN_BLOCKS
#define SPH_DOUBLE_RATES_MIN_BLOCKS 0
#endif
template<class F>
inline constexpr int ratesMinBlocks =
    F::precision == PrecisionChoice::floatPrecision ? SPH_FLOAT_RATES_MIN_BLOCKS : SPH_DOUBLE_RATES_MIN_BLOCKS;

inline int blocksFor(int n, int block) { return (n + block - 1) / block; }

// Packs the particles for the pair loops (ParticleRates.H).
template<class R>
__global__ void packKernel(RateInputs in, PackedParticleOf<R>* packed)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < in.n)
    {
        packed[i] = packParticle<R>(in, i);
    }
}

template<class F>
__global__ void wallStateKernel(int n, NeighbourGrid grid, const PackedParticle* P, PhaseTable phases,
                                RateCoefficients k, WallOutputs out)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        wallStateOf<F>(i, grid, P, phases, k, out);
    }
}

template<class F>
__global__ void __launch_bounds__(interactionBlock, ratesMinBlocks<F>) ratesKernel(int n, NeighbourGrid grid, const PackedParticleOf<typename F::Real>* P, const Vector* uViscous,
                            PhaseTable phases, RateCoefficients k, RateOutputs out)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        particleRatesOf<F>(i, grid, P, uViscous, phases, k, out);
    }
}

template<class K>
__global__ void pilotDensityKernel(int n, NeighbourGrid grid, const PackedParticle* P, double h0, double* rhoHat)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        rhoHat[i] = pilotDensityOf<K>(i, grid, P, h0);
    }
}

// Held to 4 blocks (128 registers): its records come in 16-byte words
// now (ParticleRates.H), which took it from 128 to 138 registers and 3
// blocks a multiprocessor; with the bound, 8 bytes of spills.
template<class K>
__global__ void __launch_bounds__(interactionBlock, 4) shiftingGradientKernel(int n, NeighbourGrid grid, const PackedParticle* P, double hMax,
                                       ShiftingOutputs out)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        storeShiftingGradient(i, shiftingGradientOf<K>(i, grid, P, hMax, out.normal != nullptr, out.gradU != nullptr,
                                                         out.xsph != nullptr),
                              out);
    }
}

template<class K>
__global__ void bufferStateKernel(int n, NeighbourGrid grid, const PackedParticle* P, PhaseTable phases,
                                  const OpenBoundaryZone* zones, const int* zoneOf, Vector g, double hMax,
                                  const Vector* uInlet, double t, double* rho, Vector* u)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n && zoneOf[i] >= 0)
    {
        const BufferState s = bufferStateOf<K>(i, zones[zoneOf[i]], grid, P, phases, g, hMax, uInlet[i], t);
        rho[i] = s.rho;
        u[i] = s.u;
    }
}

template<class K>
__global__ void colourGradientKernel(int n, NeighbourGrid grid, const PackedParticle* P, double hMax, Vector* normal)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        normal[i] = colourGradientOf<K>(i, grid, P, hMax);
    }
}

template<class K>
__global__ void surfaceTensionKernel(int n, NeighbourGrid grid, const PackedParticle* P, const Vector* normal,
                                     double sigma, double hMax, int dim, Vector* ace)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        ace[i] += surfaceTensionOf<K>(i, grid, P, normal, sigma, hMax, dim);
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
            wallStateKernel<F><<<blocksFor(in.n, interactionBlock), interactionBlock>>>(in.n, grid, pack(in), phases,
                                                                                       k, out);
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
        ratesKernel<F><<<blocksFor(in.n, interactionBlock), interactionBlock>>>(in.n, grid, pack<Real>(in), in.uViscous,
                                                                               phases, k, out);
        cudaCheck(cudaGetLastError(), "interaction kernel");
    }

    void pilotDensity(const NeighbourGrid& grid, const RateInputs& in, double h0, double* rhoHat) const override
    {
        pilotDensityKernel<K><<<blocksFor(in.n, interactionBlock), interactionBlock>>>(in.n, grid, pack(in), h0,
                                                                                      rhoHat);
        cudaCheck(cudaGetLastError(), "pilot density kernel");
    }

    void shiftingGradient(const NeighbourGrid& grid, const RateInputs& in, double hMax,
                          const ShiftingOutputs& out) const override
    {
        shiftingGradientKernel<K><<<blocksFor(in.n, interactionBlock), interactionBlock>>>(in.n, grid, pack(in), hMax,
                                                                                           out);
        cudaCheck(cudaGetLastError(), "shifting gradient kernel");
    }

    void surfaceTension(const NeighbourGrid& grid, const RateInputs& in, double hMax, double sigma, Vector* normal,
                        Vector* ace) const override
    {
        const PackedParticle* P = pack(in);
        colourGradientKernel<K><<<blocksFor(in.n, interactionBlock), interactionBlock>>>(in.n, grid, P, hMax, normal);
        cudaCheck(cudaGetLastError(), "colour gradient kernel");
        surfaceTensionKernel<K><<<blocksFor(in.n, interactionBlock), interactionBlock>>>(in.n, grid, P, normal, sigma,
                                                                                        hMax, F::dim, ace);
        cudaCheck(cudaGetLastError(), "surface tension kernel");
    }

    void bufferState(const NeighbourGrid& grid, const RateInputs& in, const PhaseTable& phases,
                     const OpenBoundaryZone* zones, const int* zoneOf, const Vector& g, double hMax,
                     const Vector* uInlet, double t, double* rho, Vector* u) const override
    {
        bufferStateKernel<K><<<blocksFor(in.n, interactionBlock), interactionBlock>>>(
            in.n, grid, pack(in), phases, zones, zoneOf, g, hMax, uInlet, t, rho, u);
        cudaCheck(cudaGetLastError(), "open boundary state kernel");
    }

private:
    using Real = typename F::Real;

    // The records with the other fields in R: double for every pass, Real
    // for the rates (a float build's 64-byte records, ParticleRates.H).
    template<class R = double>
    const PackedParticleOf<R>* pack(const RateInputs& in) const
    {
        DeviceArray<PackedParticleOf<R>>& packed = packedAs<R>();
        packed.resize(static_cast<std::size_t>(in.n));
        packKernel<R><<<blocksFor(in.n, 256), 256>>>(in, packed.data());
        cudaCheck(cudaGetLastError(), "packing kernel");
        return packed.data();
    }

    template<class R>
    DeviceArray<PackedParticleOf<R>>& packedAs() const
    {
        if constexpr (std::is_same_v<R, double>)
        {
            return packed_;
        }
        else
        {
            return packedFloat_;
        }
    }

    mutable DeviceArray<PackedParticle> packed_;
    mutable DeviceArray<PackedParticleOf<float>> packedFloat_;
};

template<class F>
std::unique_ptr<CudaEvaluator> makeCudaEvaluatorFor()
{
    return std::make_unique<CudaEvaluatorImpl<F>>();
}

template<int Dim, KernelChoice K, std::size_t I>
void addCudaEvaluator(std::vector<CudaEvaluatorEntry>& list)
{
    using F = FeaturesAt<Dim, K, I>;
    if constexpr (isCompiledCombination<Dim, K, I>())
    {
        list.push_back({featureKeyOf<F>(), &makeCudaEvaluatorFor<F>});
    }
}

template<int Dim, KernelChoice K, std::size_t... I>
void addCudaEvaluators(std::vector<CudaEvaluatorEntry>& list, std::index_sequence<I...>)
{
    (addCudaEvaluator<Dim, K, I>(list), ...);
}

} // namespace sph
