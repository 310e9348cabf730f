#pragma once
// What the particle loops read and write, as plain pointers into the
// structure of arrays (one view struct rather than dozens of arguments).
#include "PhaseTable.H"
#include "Vector.H"
#include "hostDevice.H"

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

// What the pair loops read of one particle, packed together: the loops
// read it for every neighbour, and one 96-byte record is a cache line or
// two where eleven arrays are eleven (each backend packs RateInputs into
// these before a pass).
struct PackedParticle
{
    Vector x;
    double h;
    Vector u;
    double rho;
    double p;
    double c;
    double m;
    int phase;
    int kind;
};

SPH_HD inline PackedParticle packParticle(const RateInputs& in, int i)
{
    return {in.x[i], in.h[i], in.u[i], in.rho[i], in.p ? in.p[i] : 0.0, in.c ? in.c[i] : 0.0, in.m[i], in.phase[i],
            in.kind[i]};
}

// The positions of packed particles, for NeighbourGrid::forEachNeighbour.
struct PackedPositions
{
    const PackedParticle* p;
    SPH_HD const Vector& operator[](int j) const { return p[j].x; }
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
