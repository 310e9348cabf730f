#pragma once
// Open boundaries (inlets and outlets) as the case describes them in
// constant/openBoundaries, read by sphParticles (which fills the buffers)
// and by sphFoam (which moves particles through them), and the host pass
// that converts, creates and removes particles at the boundary planes.
// Keywords: doc/openBoundaries.md.
#include "Dictionary.H"
#include "OpenBoundaryZone.H"
#include "ParticleFields.H"

#include <ostream>
#include <string>
#include <vector>

namespace sph
{

struct OpenBoundarySet
{
    std::vector<OpenBoundaryZone> zones;
    std::vector<std::string> names;
    // The sub-dictionary of each zone (sphParticles reads U, p, rho from it).
    std::vector<const Dictionary*> dicts;

    bool empty() const { return zones.empty(); }
    std::size_t size() const { return zones.size(); }
};

// The zones of an open-boundary dictionary; errors name file, line and
// keyword. support: the kernel's support radius at h0 (a buffer must be
// at least as deep). dict must outlive the result (dicts point into it).
OpenBoundarySet readOpenBoundaries(const Dictionary& dict, int dimensions, double dp, double support,
                                   const std::vector<std::string>& phaseNames);

std::string openBoundariesPath(const std::string& caseDir);

// The name of the extra field that holds an inlet particle's prescribed
// velocity (before the ramp): written with the fields, so that a restart
// continues the ramp and recycles the same profile.
const char* inletVelocityName();

// What one transfer did, per zone: the mass that crossed the boundary plane
// (inlets: into the fluid, net of fluid pushed back into the buffer;
// outlets: out of the fluid, net of particles coming back).
struct OpenBoundaryCounts
{
    std::vector<double> massCrossed;
    std::vector<long> created, removed;
};

// What a transfer does to the particles, worked out from positions, kinds
// and masses alone (so that the GPU backend fetches only those): after it,
// particle k is a copy of particle order[k] with kind kind[k]; the copies
// from firstSpawn on are the new inlet particles, moved by shift[k -
// firstSpawn]. reorders: false when order is the identity (kinds only).
struct OpenBoundaryPlan
{
    std::vector<int> order;
    std::vector<int> kind;
    std::size_t firstSpawn = 0;
    std::vector<Vector> shift;
    bool reorders = false;
    bool kindsChange = false;
};

class OpenBoundaryTransfer
{
public:
    OpenBoundaryTransfer() = default;
    OpenBoundaryTransfer(std::vector<OpenBoundaryZone> zones, double dp);

    bool empty() const { return zones_.empty(); }
    const std::vector<OpenBoundaryZone>& zones() const { return zones_; }

    // Adds the inlet velocity field on a fresh start (the generated U).
    void prepare(ParticleFields& f) const;

    // At the boundary planes: inlet particles that crossed into the domain
    // become fluid and leave a new inlet particle one buffer depth behind;
    // fluid entering an outlet buffer becomes outlet; outlet particles past
    // the buffer's far end are removed, as is fluid pushed back into an
    // inlet buffer. The cumulative counts grow by what this call did.
    void transfer(ParticleFields& f);

    // The same in two parts: what to do (the counts grow here), and doing
    // it to a set of fields.
    OpenBoundaryPlan plan(const std::vector<Vector>& position, const std::vector<int>& kind,
                          const std::vector<double>& mass);
    static void apply(const OpenBoundaryPlan& plan, ParticleFields& f);

    const OpenBoundaryCounts& totals() const { return totals_; }

private:
    std::vector<OpenBoundaryZone> zones_;
    double tolerance_ = 0;
    OpenBoundaryCounts totals_;
};

} // namespace sph
