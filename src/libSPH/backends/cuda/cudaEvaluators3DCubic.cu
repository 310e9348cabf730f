// Instantiates the CUDA kernels of every supported combination for 3-D with the cubicSpline kernel.
#include "CudaEvaluatorImpl.cuh"

namespace sph
{

void addCudaEvaluators3DCubic(std::vector<CudaEvaluatorEntry>& list)
{
    addCudaEvaluators<3, KernelChoice::cubicSpline>(list, std::make_index_sequence<nCombinationsPerKernel>{});
}

} // namespace sph
