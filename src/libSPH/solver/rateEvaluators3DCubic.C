// Instantiates every supported combination of terms for 3-D with the cubicSpline kernel.
#include "RateEvaluatorList.H"

namespace sph
{

void addEvaluators3DCubic(std::vector<EvaluatorEntry>& list)
{
    addEvaluators<3, KernelChoice::cubicSpline>(list, std::make_index_sequence<nCombinationsPerKernel>{});
}

} // namespace sph
