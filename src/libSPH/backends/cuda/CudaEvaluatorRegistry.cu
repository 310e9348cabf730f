#include "CudaEvaluatorImpl.cuh"
#include "error.H"

namespace sph
{

std::unique_ptr<CudaEvaluator> makeCudaEvaluator(const FeatureKey& key)
{
    static const std::vector<CudaEvaluatorEntry> list = [] {
        std::vector<CudaEvaluatorEntry> l;
        addCudaEvaluators2DWendland(l);
        addCudaEvaluators2DCubic(l);
        addCudaEvaluators3DWendland(l);
        addCudaEvaluators3DCubic(l);
        addCudaEvaluators2DWendlandC4(l);
        addCudaEvaluators3DWendlandC4(l);
        return l;
    }();
    for (const auto& e : list)
    {
        if (e.key == key)
        {
            return e.make();
        }
    }
    throw FatalError("No CUDA kernel is compiled for\n    " + key.name());
}

} // namespace sph
