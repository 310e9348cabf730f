#pragma once
// Particle storage as a structure of arrays: one std::vector per field, all
// of the same length. Fields a model adds live in the extra maps and travel
// to disk with the rest.
#include "Vector.H"

#include <map>
#include <string>
#include <vector>

namespace sph
{

struct ParticleFields
{
    std::vector<Vector> position;
    std::vector<Vector> U;
    std::vector<double> rho;
    std::vector<double> p;
    std::vector<double> mass;
    std::vector<double> h;
    std::vector<int> phase;   // index into phaseNames
    std::vector<int> kind;    // ParticleKind

    std::vector<std::string> phaseNames;

    std::map<std::string, std::vector<double>> extraScalars;
    std::map<std::string, std::vector<Vector>> extraVectors;

    std::size_t size() const { return position.size(); }
    void resize(std::size_t n);
    void reserve(std::size_t n);

    // Appends one particle; the extra fields get zeros.
    void append(const Vector& x, const Vector& u, double rho_, double p_, double m, double h_, int ph,
                int k);

    // Reorders every field: particle k of the result is particle order[k].
    void permute(const std::vector<int>& order);
    // The same for any list of particles: particle k of the result is
    // particle order[k] (some may be left out, some repeated).
    void select(const std::vector<int>& order);

    // Throws FatalError naming the field whose length differs.
    void checkSizes() const;

    // Count per kind.
    std::vector<std::size_t> countByKind() const;
};

} // namespace sph
