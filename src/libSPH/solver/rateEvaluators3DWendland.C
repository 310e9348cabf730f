// Instantiates every supported combination of terms for 3-D with the wendlandC2 kernel.
#include "RateEvaluatorList.H"

namespace sph
{

void addEvaluators3DWendland(std::vector<EvaluatorEntry>& list)
{
    addEvaluators<3, KernelChoice::wendlandC2>(list, std::make_index_sequence<nCombinationsPerKernel>{});
}

} // namespace sph
