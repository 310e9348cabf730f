#pragma once
// Writes particle fields as VTK XML PolyData (.vtp) for ParaView, plus the
// ParaView ".vtp.series" file that lists every time. Kept out of sphToVTK.C
// so that the tests can call it directly.
//
// Layout inside the output folder (normally <case>/VTK):
//   <case>_<timeName>.vtp     one per time directory
//   <case>.vtp.series         JSON: {"file-series-version":"1.0","files":[...]}
// Both are written to a hidden temporary name and renamed into place, so a
// reader never sees a half-written file.
#include "ParticleFields.H"

#include <string>
#include <vector>

namespace sph
{

struct VTKSeriesEntry
{
    std::string name;  // file name, relative to the output folder
    double time;
};

class VTKParticleWriter
{
public:
    // fields: the point-data arrays to write (empty: all). ascii: plain
    // uncompressed text, for debugging; otherwise zlib-compressed raw binary.
    VTKParticleWriter(std::string outputDir, std::string caseName, bool ascii = false,
                      std::vector<std::string> fields = {});

    const std::string& outputDir() const { return outputDir_; }
    std::string fileName(const std::string& timeName) const;  // "<case>_<timeName>.vtp"
    std::string seriesFileName() const;                       // "<case>.vtp.series"

    // The point-data arrays f gives, in the order written; a FatalError
    // when a requested field is not among them.
    std::vector<std::string> arrayNames(const ParticleFields& f, const std::string& timeName = "") const;

    // Writes <outputDir>/fileName(timeName) (creating outputDir) and returns its path.
    std::string write(const ParticleFields& f, double time, const std::string& timeName) const;

    // The .vtp files of this case now in outputDir, and those in known (just
    // written, or about to be in a dry run), sorted by time. A time comes from
    // known, else from the existing .series (exact values), else from the
    // time name inside the file name.
    std::vector<VTKSeriesEntry> seriesEntries(const std::vector<VTKSeriesEntry>& known = {}) const;

    // Rewrites the .series from seriesEntries(known); returns its path.
    std::string writeSeries(const std::vector<VTKSeriesEntry>& known = {}) const;

private:
    std::string outputDir_;
    std::string caseName_;
    bool ascii_;
    std::vector<std::string> fields_;

    bool selected(const std::string& name) const;
};

// The JSON text of a series file (times with full precision).
std::string seriesJson(const std::vector<VTKSeriesEntry>& entries);

// The entries of a series file's text; an empty list when it cannot be parsed.
std::vector<VTKSeriesEntry> parseSeriesJson(const std::string& text);

// "(U p)", "U p" or "U,p" to {"U", "p"}.
std::vector<std::string> parseWordList(const std::string& text);

} // namespace sph
