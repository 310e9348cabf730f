// Instantiates the CUDA kernels of every supported combination for 2-D with the cubicSpline kernel.
#include "CudaEvaluatorImpl.cuh"

namespace sph
{

void addCudaEvaluators2DCubic(std::vector<CudaEvaluatorEntry>& list)
{
    addCudaEvaluators<2, KernelChoice::cubicSpline>(list, std::make_index_sequence<nCombinationsPerKernel>{});
}

} // namespace sph
