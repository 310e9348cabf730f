#include "RateEvaluatorList.H"
#include "error.H"

namespace sph
{

static const std::vector<EvaluatorEntry>& registry()
{
    static const std::vector<EvaluatorEntry> list = [] {
        std::vector<EvaluatorEntry> l;
        addEvaluators2DWendland(l);
        addEvaluators2DCubic(l);
        addEvaluators3DWendland(l);
        addEvaluators3DCubic(l);
        addEvaluators2DWendlandC4(l);
        addEvaluators3DWendlandC4(l);
        return l;
    }();
    return list;
}

std::vector<FeatureKey> supportedFeatureKeys()
{
    std::vector<FeatureKey> keys;
    for (const auto& e : registry())
    {
        keys.push_back(e.key);
    }
    return keys;
}

std::unique_ptr<RateEvaluator> makeRateEvaluator(const FeatureKey& key)
{
    for (const auto& e : registry())
    {
        if (e.key == key)
        {
            return e.make();
        }
    }
    std::string list;
    for (const auto& e : registry())
    {
        list += "    " + e.key.name() + "\n";
    }
    throw FatalError("No particle loop is compiled for\n    " + key.name() + "\nThe supported combinations are:\n" + list);
}

} // namespace sph
