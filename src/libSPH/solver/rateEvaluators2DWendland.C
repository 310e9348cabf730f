// Instantiates every supported combination of terms for 2-D with the wendlandC2 kernel.
#include "RateEvaluatorList.H"

namespace sph
{

void addEvaluators2DWendland(std::vector<EvaluatorEntry>& list)
{
    addEvaluators<2, KernelChoice::wendlandC2>(list, std::make_index_sequence<nCombinationsPerKernel>{});
}

} // namespace sph
