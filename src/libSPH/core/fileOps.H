#pragma once
// File operations that never leave a half-written result behind: write to a
// temporary name in the same folder, then rename over the final name.
#include <string>
#include <vector>

namespace sph
{

// Writes content to path atomically.
void writeFileAtomic(const std::string& path, const std::string& content);

// A fresh, hidden temporary directory beside finalDir (same file system).
std::string makeTempDirBeside(const std::string& finalDir);

// Moves a completely written tmpDir to finalDir. An existing finalDir is
// swapped out in one step (renameat2 RENAME_EXCHANGE where the file system
// has it) and then removed, so finalDir is never missing or half-written.
void commitDirectory(const std::string& tmpDir, const std::string& finalDir);

bool isDirectory(const std::string& path);
bool isFile(const std::string& path);
std::string readFile(const std::string& path);  // FatalError when unreadable
std::string absolutePath(const std::string& path);

} // namespace sph
