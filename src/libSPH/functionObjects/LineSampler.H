#pragma once
// Samples particle fields along the lines of a "sets" description and
// writes them in OpenFOAM's raw set format. Shared by the "sets" function
// object (during a run) and the sphSample utility (afterwards); both read
// the same keywords:
//
//   fields              (U p phase);   // U rho p mass h phase and extra fields
//   sets                { name { type uniform; axis y; start (..); end (..); nPoints 21; } }
//                       // or ( name { ... } ) as OpenFOAM v1912 writes it
//   setFormat           raw;           // the only format (default)
//   interpolationScheme cellPoint;     // accepted for OpenFOAM users, ignored:
//                                      // particles are always Shepard-interpolated
//
// Per set and time, the scalar fields go together into <set>_<s1>_<s2>.xy
// and the vector fields into <set>_<v1>_<v2>.xy (fields in the order given):
// one line per point, the coordinate column(s) of the set's axis then the
// values (3 columns per vector), separated by spaces, in shortest exact
// text, no header. Points that no fluid particle reaches are left out
// (with one warning per set), as OpenFOAM leaves out points outside the mesh.
#include "FunctionObject.H"
#include "SampleSet.H"

#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace sph
{

class LineSampler
{
public:
    // One set sampled at one time.
    struct Result
    {
        std::size_t set = 0;              // index into sets()
        std::vector<std::size_t> points;  // the set's points that fluid reaches
        std::vector<std::string> scalarNames, vectorNames;
        std::vector<std::vector<double>> scalars;  // [field][k], k over points
        std::vector<std::vector<Vector>> vectors;
    };

    // Reads fields, sets, setFormat and interpolationScheme from dict;
    // errors are FatalIOErrors at the keyword. The field names are checked
    // when there are fields to check them against (sample, checkFields).
    explicit LineSampler(const Dictionary& dict);

    const std::vector<SampleSet>& sets() const { return sets_; }
    const std::vector<std::string>& fieldNames() const { return fieldNames_; }

    // The names "fields" may hold for these particle fields.
    static std::vector<std::string> validFieldNames(const ParticleFields& f);

    // FatalIOError at the "fields" keyword, listing the valid names, when
    // a name is not a field of f.
    void checkFields(const ParticleFields& f) const;

    // Interpolates every field at every point of every set.
    std::vector<Result> sample(const RunState& state);

    // The names of the files of one result ("<set>_U.xy", "<set>_p_rho.xy").
    std::vector<std::string> fileNames(const Result& r) const;
    // The raw text of one result's scalar (vectors = false) or vector file.
    std::string rawText(const Result& r, bool vectors) const;

    // Writes every result into dir (postProcessing/<name>/<time>), which
    // appears complete or not at all: the files go into a temporary
    // directory that replaces dir in one step. Returns the paths written.
    std::vector<std::string> write(const std::vector<Result>& results, const std::string& dir) const;

    // Where warnings go (default std::cout, as the solver's log).
    void setLog(std::ostream& os) { log_ = &os; }

private:
    std::vector<std::string> fieldNames_;
    std::vector<SampleSet> sets_;
    // Where "fields" was written, for errors found once the fields are known.
    std::string dictName_, fieldsFile_;
    int fieldsLine_ = 0;

    std::ostream* log_;
    std::set<std::string> warned_;  // sets with left-out points, warned once
};

} // namespace sph
