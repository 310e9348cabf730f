#pragma once
// Warns about keywords that were read from a file but never looked up:
// usually a typo ("dpp" for "dp") that would otherwise be silently ignored.
#include "Dictionary.H"

#include <ostream>

namespace sph
{

// Returns the number of unused keywords printed.
std::size_t reportUnusedKeys(std::ostream& os, const Dictionary& dict);

} // namespace sph
