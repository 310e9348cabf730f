#include "ParticleKind.H"

namespace sph
{

const std::vector<std::string>& particleKindNames()
{
    static const std::vector<std::string> names{"fluid", "wall", "movingWall", "inlet", "outlet"};
    return names;
}

const std::string& kindName(ParticleKind k)
{
    return particleKindNames().at(static_cast<std::size_t>(k));
}

bool kindFromName(const std::string& name, ParticleKind& k)
{
    const auto& names = particleKindNames();
    for (std::size_t i = 0; i < names.size(); ++i)
    {
        if (names[i] == name)
        {
            k = static_cast<ParticleKind>(i);
            return true;
        }
    }
    return false;
}

} // namespace sph
