// Instantiates the CUDA kernels of every supported combination for 2-D with the wendlandC4 kernel.
#include "CudaEvaluatorImpl.cuh"

namespace sph
{

void addCudaEvaluators2DWendlandC4(std::vector<CudaEvaluatorEntry>& list)
{
    addCudaEvaluators<2, KernelChoice::wendlandC4>(list, std::make_index_sequence<nCombinationsPerKernel>{});
}

} // namespace sph
