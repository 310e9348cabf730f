#include "reportUnusedKeys.H"

namespace sph
{

std::size_t reportUnusedKeys(std::ostream& os, const Dictionary& dict)
{
    const auto unused = dict.unusedEntries(true);
    for (const auto& u : unused)
    {
        os << "--> FOAM Warning : keyword '" << u.key << "' in " << u.file << " at line " << u.line
           << " is not used (misspelt or not valid here)";
        if (!u.suggestion.empty())
        {
            os << "; did you mean '" << u.suggestion << "'?";
        }
        os << '\n';
    }
    return unused.size();
}

} // namespace sph
