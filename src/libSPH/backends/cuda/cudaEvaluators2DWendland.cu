// Instantiates the CUDA kernels of every supported combination for 2-D with the wendlandC2 kernel.
#include "CudaEvaluatorImpl.cuh"

namespace sph
{

void addCudaEvaluators2DWendland(std::vector<CudaEvaluatorEntry>& list)
{
    addCudaEvaluators<2, KernelChoice::wendlandC2>(list, std::make_index_sequence<nCombinationsPerKernel>{});
}

} // namespace sph
