// Instantiates every supported combination of terms for 3-D with the wendlandC4 kernel.
#include "RateEvaluatorList.H"

namespace sph
{

void addEvaluators3DWendlandC4(std::vector<EvaluatorEntry>& list)
{
    addEvaluators<3, KernelChoice::wendlandC4>(list, std::make_index_sequence<nCombinationsPerKernel>{});
}

} // namespace sph
