#include "reportUnusedKeys.H"

namespace sph
{

std::size_t reportUnusedKeys(std::ostream& os, const Dictionary& dict)
{
    const auto unused = dict.unusedKeys(true);
    for (const auto& k : unused)
    {
        os << "--> FOAM Warning : keyword '" << k << "' in " << dict.fileName()
           << " is not used (misspelt or not valid here)\n";
    }
    return unused.size();
}

} // namespace sph
