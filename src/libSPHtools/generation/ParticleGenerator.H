#pragma once
// Turns system/sphParticlesDict into particles: a lattice of spacing dp,
// fluid regions (shape, phase by name or by expression, initial U, p, rho)
// (optionally jittered off the lattice) and wall regions (a shape, or N
// layers outside sides of the domain box),
// with periodic directions fitted so that images tile exactly.
// See doc/sphParticlesDict.md for every keyword.
#include "Dictionary.H"
#include "generation/InitialValue.H"
#include "generation/Lattice.H"
#include "ParticleFields.H"
#include "PhaseProperties.H"
#include "geometry/BoundBox.H"
#include "geometry/Shape.H"

#include <array>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace sph
{

class ParticleGenerator
{
public:
    // Reads and checks everything; errors name file, line and keyword.
    // openBoundaries: constant/openBoundaries when the case has one (its
    // buffers are filled as regions of kind inlet or outlet); it must
    // outlive the generator.
    ParticleGenerator(const Dictionary& dict, const PhaseProperties& phases,
                      const Dictionary* openBoundaries = nullptr);

    // Lays out the particles; overlapping or empty regions are errors.
    ParticleFields generate();

    void printSummary(std::ostream& os, const ParticleFields& f) const;

    // What the solver needs to know about the particle set (constant/domain).
    Dictionary domainDict(const ParticleFields& f) const;

    int dimensions() const { return dims_; }
    double dp() const { return dp_; }
    double h0() const { return h0_; }
    const BoundBox& domain() const { return domain_; }
    bool periodic(int axis) const { return periodic_[static_cast<std::size_t>(axis)]; }

private:
    struct Region
    {
        std::string name;
        const Dictionary* dict = nullptr;
        bool wall = false;
        int kind = 0;
        ShapePtr shape;
        int phase = -1;  // fixed phase, or -1 when chosen by rules
        std::vector<std::pair<int, std::shared_ptr<Expression>>> phaseRules;
        std::shared_ptr<VectorInitialValue> U;
        std::shared_ptr<ScalarInitialValue> p;
        std::shared_ptr<ScalarInitialValue> rho;  // null: from p through Tait
        double jitter = 0;  // fluid: the lattice's disorder, in dp (LatticeJitter.H)
        std::size_t count = 0;
    };

    void readDomain(const Dictionary& dict);
    void readOpenBoundaries(const Dictionary& dict);
    Region readRegion(const Dictionary& dict, const std::string& name, bool wall) const;
    void readPhase(const Dictionary& dict, Region& r) const;
    ShapePtr wallLayers(const Dictionary& dict) const;
    int phaseAt(const Region& r, const Vector& x) const;

    const Dictionary& dict_;
    const PhaseProperties& phases_;
    int dims_ = 2;
    double dp_ = 0;
    double h0_ = 0;
    BoundBox domain_;
    std::array<bool, 3> periodic_{{false, false, false}};
    std::array<long, 3> nPeriodic_{{0, 0, 0}};
    std::vector<Region> regions_;
};

} // namespace sph
