// Instantiates the CUDA kernels of every supported combination for 3-D with the wendlandC2 kernel.
#include "CudaEvaluatorImpl.cuh"

namespace sph
{

void addCudaEvaluators3DWendland(std::vector<CudaEvaluatorEntry>& list)
{
    addCudaEvaluators<3, KernelChoice::wendlandC2>(list, std::make_index_sequence<nCombinationsPerKernel>{});
}

} // namespace sph
