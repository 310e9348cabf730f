#pragma once
// Computes the time derivatives of the particles for one combination of
// enabled terms. The combination is chosen once at start-up (makeRateEvaluator)
// and the loops inside are compiled for it.
#include "CellList.H"
#include "InteractionFeatures.H"
#include "OpenBoundaryZone.H"
#include "ParticleRates.H"
#include "ParticleShifting.H"

#include <memory>
#include <string>
#include <vector>

namespace sph
{

class RateEvaluator
{
public:
    virtual ~RateEvaluator() = default;

    virtual FeatureKey key() const = 0;

    // Kernel support in units of h.
    virtual double support() const = 0;
    virtual double W(double r, double h) const = 0;

    // No-slip walls: pressure, density and viscous velocity from the fluid.
    virtual void wallState(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in,
                           const PhaseTable& phases, const RateCoefficients& k, WallOutputs& out) const = 0;

    // Variable smoothing length: the pilot density (eq. 17) of the fluid particles.
    virtual void pilotDensity(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in, double h0,
                              double* rhoHat) const = 0;

    // Shifting: grad C (eq. 16) and div r of the fluid particles, and the
    // interface normal and grad u where their outputs are not null.
    virtual void shiftingGradient(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in,
                                  double hMax, const ShiftingOutputs& out) const = 0;

    // Open boundaries: rho and U of the buffer particles (zoneOf[i] >= 0),
    // extrapolated from the fluid (in.p must hold the pressures).
    virtual void bufferState(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in,
                             const PhaseTable& phases, const OpenBoundaryZone* zones, const int* zoneOf,
                             const Vector& g, double hMax, const Vector* uInlet, double t, double* rho,
                             Vector* u) const = 0;

    // Surface tension: ace[i] += the continuum surface force's acceleration
    // of each fluid particle; normal: scratch of in.n vectors.
    virtual void surfaceTension(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in, double hMax,
                                double sigma, Vector* normal, Vector* ace) const = 0;

    // dv/dt (without body forces) and drho/dt of every particle.
    virtual void rates(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in,
                       const PhaseTable& phases, const RateCoefficients& k, RateOutputs& out) const = 0;
};

// The evaluator compiled for this combination; a FatalError lists the
// supported ones when it is not among them.
std::unique_ptr<RateEvaluator> makeRateEvaluator(const FeatureKey& key);

std::vector<FeatureKey> supportedFeatureKeys();

} // namespace sph
