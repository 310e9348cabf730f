#pragma once
// A reproducible disorder of the lattice (sphParticlesDict: a fluid region's
// jitter): each point moves by jitter dp times a pseudo-random number in
// [-1, 1) per axis, drawn from its lattice index alone, so the arrangement
// is the same for every run, region order and thread count. A perfect
// lattice is a special state for SPH (rows slide over each other without
// the noise of a disordered arrangement); tests of how a flow behaves in
// the disordered arrangements of real runs start from a jittered one.
#include "Vector.H"
#include "generation/Lattice.H"

#include <cstdint>

namespace sph
{

// splitmix64 (Steele, Lea and Flood 2014): a well-mixed 64-bit hash.
inline std::uint64_t splitMix64(std::uint64_t z)
{
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// The unit offset of lattice point n: components in [-1, 1), z = 0 in 2-D.
inline Vector latticeJitter(const LatticeIndex& n, int dimensions)
{
    std::uint64_t h = splitMix64(static_cast<std::uint64_t>(n.i));
    h = splitMix64(h ^ static_cast<std::uint64_t>(n.j));
    h = splitMix64(h ^ static_cast<std::uint64_t>(n.k));
    Vector v;
    for (int a = 0; a < dimensions; ++a)
    {
        h = splitMix64(h);
        // the top 53 bits as a double in [0, 1), then to [-1, 1)
        v[a] = 2.0 * static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0) - 1.0;
    }
    return v;
}

} // namespace sph
