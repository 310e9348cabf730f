#pragma once
// What a particle is. Stored as a label field "kind" on disk; the names are
// written in that file's header (kindNames) so the file describes itself.
#include "hostDevice.H"

#include <string>
#include <vector>

namespace sph
{

enum class ParticleKind : int
{
    fluid = 0,
    wall = 1,        // fixed boundary particle
    movingWall = 2,  // boundary particle with a prescribed velocity
    inlet = 3,       // buffer particle of an inflow zone
    outlet = 4       // buffer particle of an outflow zone
};

inline constexpr int nParticleKinds = 5;

const std::vector<std::string>& particleKindNames();
const std::string& kindName(ParticleKind k);
// False when the name is unknown.
bool kindFromName(const std::string& name, ParticleKind& k);

SPH_HD inline bool isFluidKind(int k)
{
    return k == static_cast<int>(ParticleKind::fluid);
}

SPH_HD inline bool isBoundaryKind(int k)
{
    return k == static_cast<int>(ParticleKind::wall) || k == static_cast<int>(ParticleKind::movingWall);
}

} // namespace sph
