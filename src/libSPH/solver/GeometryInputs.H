#pragma once
// The pair-loop inputs that need no equation of state (positions, velocity,
// density, mass, h, phase, kind) straight from the fields: what the
// distribution passes (pilot density, shifting, surface tension) read.
#include "ParticleFields.H"
#include "ParticleRates.H"

namespace sph
{

inline RateInputs geometryInputs(const ParticleFields& f)
{
    RateInputs in;
    in.n = static_cast<int>(f.size());
    in.x = f.position.data();
    in.u = f.U.data();
    in.rho = f.rho.data();
    in.m = f.mass.data();
    in.h = f.h.data();
    in.phase = f.phase.data();
    in.kind = f.kind.data();
    return in;
}

} // namespace sph
