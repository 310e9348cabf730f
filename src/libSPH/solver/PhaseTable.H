#pragma once
// Per-phase constants the particle loops read, by value (trivially
// copyable, so a CUDA kernel can take it as an argument too).
#include "hostDevice.H"

namespace sph
{

struct PhaseConstants
{
    double rho0 = 1000;
    double gamma = 7;
    double B = 0;       // Tait coefficient
    double c0 = 0;
    double mu = 0;      // dynamic viscosity rho0 nu
    double alpha = 0;   // artificial viscosity coefficient
};

struct PhaseTable
{
    static constexpr int maxPhases = 8;
    int n = 0;
    PhaseConstants phase[maxPhases];

    SPH_HD const PhaseConstants& operator[](int i) const { return phase[i]; }
};

} // namespace sph
