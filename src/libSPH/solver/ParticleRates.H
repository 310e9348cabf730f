#pragma once
// What the particle loops read and write, as plain pointers into the
// structure of arrays (one view struct rather than dozens of arguments).
#include "PhaseTable.H"
#include "Vector.H"

namespace sph
{

struct RateInputs
{
    int n = 0;
    const Vector* x = nullptr;
    const Vector* u = nullptr;
    const double* rho = nullptr;
    const double* p = nullptr;
    const double* c = nullptr;      // sound speed
    const double* m = nullptr;
    const double* h = nullptr;
    const int* phase = nullptr;
    const int* kind = nullptr;
    const Vector* uViscous = nullptr;  // walls: the velocity the viscous term sees
};

struct RateOutputs
{
    Vector* ace = nullptr;     // dv/dt without body forces
    double* arho = nullptr;    // drho/dt
    double* sigma = nullptr;   // max_j |h v_ij . r_ij / (r^2 + eta^2)| (time step)
};

// The wall state the no-slip model extrapolates from the fluid (Adami et al. 2012).
struct WallOutputs
{
    double* p = nullptr;
    double* rho = nullptr;
    Vector* uViscous = nullptr;
};

struct RateCoefficients
{
    Vector bodyAcceleration;  // g + extra body force: the hydrostatic field walls extrapolate with
    double delta = 0;         // density diffusion coefficient
    double hMax = 0;          // largest h: the search radius is support * hMax
};

} // namespace sph
