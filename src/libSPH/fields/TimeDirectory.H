#pragma once
// A time directory of particle fields ("0/", "0.05/"), written atomically:
// every file goes into a hidden temporary directory that is renamed into
// place only when complete, so a killed run never leaves half a time behind.
#include "FieldIO.H"
#include "ParticleFields.H"

#include <string>
#include <vector>

namespace sph
{

struct TimeState
{
    double value = 0;     // the time itself, exact (uniform/time)
    double deltaT = 0;    // last time step
    long index = 0;       // time-step index
};

// Writes caseDir/timeName/ with every field and uniform/time.
void writeTimeDirectory(const std::string& caseDir, const std::string& timeName, const ParticleFields& f,
                        const TimeState& time, const FieldFormat& format);

// Reads every standard field (and extra scalar/vector fields found there).
ParticleFields readTimeDirectory(const std::string& caseDir, const std::string& timeName,
                                 TimeState* time = nullptr);

// The names of the standard fields, as files.
const std::vector<std::string>& standardFieldNames();

} // namespace sph
