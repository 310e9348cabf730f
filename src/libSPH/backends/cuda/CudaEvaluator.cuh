#pragma once
// The CUDA interaction kernels for one combination of enabled terms: each
// thread calls the per-particle function of ParticleInteractions.H that the
// OpenMP loops call, so no formula is written twice. The combination is
// chosen once at start-up (makeCudaEvaluator) from the list the OpenMP
// loops are instantiated from (FeaturesAt in InteractionFeatures.H).
#include "InteractionFeatures.H"
#include "NeighbourGrid.H"
#include "OpenBoundaryZone.H"
#include "ParticleShifting.H"
#include "ParticleRates.H"

#include <memory>
#include <utility>
#include <vector>

namespace sph
{

class CudaEvaluator
{
public:
    virtual ~CudaEvaluator() = default;
    virtual FeatureKey key() const = 0;
    // All pointers are GPU memory.
    virtual void wallState(const NeighbourGrid& grid, const RateInputs& in, const PhaseTable& phases,
                           const RateCoefficients& k, const WallOutputs& out) const = 0;
    virtual void rates(const NeighbourGrid& grid, const RateInputs& in, const PhaseTable& phases,
                       const RateCoefficients& k, const RateOutputs& out) const = 0;
    virtual void pilotDensity(const NeighbourGrid& grid, const RateInputs& in, double h0, double* rhoHat) const = 0;
    virtual void shiftingGradient(const NeighbourGrid& grid, const RateInputs& in, double hMax,
                                  const ShiftingOutputs& out) const = 0;
    // Surface tension: ace[i] += its acceleration; normal: scratch (in.n).
    virtual void surfaceTension(const NeighbourGrid& grid, const RateInputs& in, double hMax, double sigma,
                                Vector* normal, Vector* ace) const = 0;
    // Open boundaries: rho and u of the buffer particles (zoneOf[i] >= 0).
    virtual void bufferState(const NeighbourGrid& grid, const RateInputs& in, const PhaseTable& phases,
                             const OpenBoundaryZone* zones, const int* zoneOf, const Vector& g, double hMax,
                             const Vector* uInlet, double t, double* rho, Vector* u) const = 0;
};

// A FatalError when the combination is not compiled (it is the CPU list).
std::unique_ptr<CudaEvaluator> makeCudaEvaluator(const FeatureKey& key);

using CudaEvaluatorFactory = std::unique_ptr<CudaEvaluator> (*)();

struct CudaEvaluatorEntry
{
    FeatureKey key;
    CudaEvaluatorFactory make;
};

void addCudaEvaluators2DWendland(std::vector<CudaEvaluatorEntry>& list);
void addCudaEvaluators2DCubic(std::vector<CudaEvaluatorEntry>& list);
void addCudaEvaluators3DWendland(std::vector<CudaEvaluatorEntry>& list);
void addCudaEvaluators3DCubic(std::vector<CudaEvaluatorEntry>& list);
void addCudaEvaluators2DWendlandC4(std::vector<CudaEvaluatorEntry>& list);
void addCudaEvaluators3DWendlandC4(std::vector<CudaEvaluatorEntry>& list);

} // namespace sph
