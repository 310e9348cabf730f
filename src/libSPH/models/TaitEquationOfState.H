#pragma once
// Tait's equation of state, P = B [(rho/rho0)^gamma - 1] with B = c0^2 rho0 / gamma
// (paper eq. 11; eq. 13 applies it per phase).
#include "hostDevice.H"

#include <cmath>

namespace sph
{

struct TaitEquationOfState
{
    double rho0 = 1000;
    double gamma = 7;
    double B = 0;

    TaitEquationOfState() = default;
    SPH_HD TaitEquationOfState(double rho0_, double gamma_, double B_) : rho0(rho0_), gamma(gamma_), B(B_) {}

    static double bFromSoundSpeed(double c0, double rho0, double gamma) { return c0 * c0 * rho0 / gamma; }

    // Eq. 11.
    SPH_HD double pressure(double rho) const { return B * (std::pow(rho / rho0, gamma) - 1); }

    // Eq. 11 solved for rho: the density that carries pressure p (initial
    // hydrostatic states). p <= -B has no density.
    SPH_HD double density(double p) const { return rho0 * std::pow(1 + p / B, 1 / gamma); }

    // c^2 = dP/drho = B gamma / rho0 (rho/rho0)^(gamma - 1).
    SPH_HD double soundSpeed(double rho) const
    {
        return std::sqrt(B * gamma / rho0 * std::pow(rho / rho0, gamma - 1));
    }
};

} // namespace sph
