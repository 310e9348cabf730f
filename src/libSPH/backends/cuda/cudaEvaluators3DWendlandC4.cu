// Instantiates the CUDA kernels of every supported combination for 3-D with the wendlandC4 kernel.
#include "CudaEvaluatorImpl.cuh"

namespace sph
{

void addCudaEvaluators3DWendlandC4(std::vector<CudaEvaluatorEntry>& list)
{
    addCudaEvaluators<3, KernelChoice::wendlandC4>(list, std::make_index_sequence<nCombinationsPerKernel>{});
}

} // namespace sph
