// Instantiates every supported combination of terms for 2-D with the cubicSpline kernel.
#include "RateEvaluatorList.H"

namespace sph
{

void addEvaluators2DCubic(std::vector<EvaluatorEntry>& list)
{
    addEvaluators<2, KernelChoice::cubicSpline>(list, std::make_index_sequence<nCombinationsPerKernel>{});
}

} // namespace sph
