#pragma once
// The one list of supported term combinations. Each (dimension, kernel)
// pair is instantiated in its own translation unit (rateEvaluators*.C) so
// that builds stay parallel; makeRateEvaluator() picks from them.
#include "RateEvaluatorImpl.H"

#include <memory>
#include <utility>
#include <vector>

namespace sph
{

using EvaluatorFactory = std::unique_ptr<RateEvaluator> (*)();

struct EvaluatorEntry
{
    FeatureKey key;
    EvaluatorFactory make;
};

template<class F>
std::unique_ptr<RateEvaluator> makeEvaluatorFor()
{
    return std::make_unique<RateEvaluatorImpl<F>>();
}

template<int Dim, KernelChoice K, std::size_t I>
void addEvaluator(std::vector<EvaluatorEntry>& list)
{
    using F = FeaturesAt<Dim, K, I>;
    if constexpr (isCompiledCombination<Dim, K, I>())
    {
        list.push_back({featureKeyOf<F>(), &makeEvaluatorFor<F>});
    }
}

template<int Dim, KernelChoice K, std::size_t... I>
void addEvaluators(std::vector<EvaluatorEntry>& list, std::index_sequence<I...>)
{
    (addEvaluator<Dim, K, I>(list), ...);
}

void addEvaluators2DWendland(std::vector<EvaluatorEntry>& list);
void addEvaluators2DCubic(std::vector<EvaluatorEntry>& list);
void addEvaluators3DWendland(std::vector<EvaluatorEntry>& list);
void addEvaluators3DCubic(std::vector<EvaluatorEntry>& list);
void addEvaluators2DWendlandC4(std::vector<EvaluatorEntry>& list);
void addEvaluators3DWendlandC4(std::vector<EvaluatorEntry>& list);

} // namespace sph
