#pragma once
// What the solver steps: the particles and their time scheme on one
// backend, OpenMP (SPHSystem) or CUDA (backends/cuda/CudaSystem), picked
// once at start-up. The host-side logic both backends share (set-up
// checks, the time-step choice, the message on a broken state) is here, so
// that they stop, limit and report alike.
#include "OpenBoundaries.H"
#include "ParticleFields.H"
#include "RateEvaluator.H"
#include "SolverSettings.H"

#include <functional>
#include <memory>
#include <string>

namespace sph
{

struct TimeStepLimits
{
    double maxCo = 0.2;
    double maxDeltaT = 1e300;
    bool adjust = true;
    double fixedDeltaT = 0;  // when !adjust
};

struct StepReport
{
    double deltaT = 0;
    std::string limitedBy;  // "acoustic", "force", "viscous", "maxDeltaT", "write time", "fixed"
    double viscousLimit = 0;  // the step's viscous limit, 0 without laminar viscosity (Verlet's Euler steps)
};

class ParticleSystem
{
public:
    virtual ~ParticleSystem() = default;

    // Advances one step of the time scheme from time t. adjustForWrite may
    // shorten the step so that it lands on a write time. Throws FatalError
    // (the state stays at the start of the step) on a NaN or a particle
    // escaping.
    virtual StepReport step(long index, double t, const TimeStepLimits& limits,
                            const std::function<double(double)>& adjustForWrite) = 0;

    // The current state on the host (a GPU backend copies it back on demand).
    virtual const ParticleFields& fields() const = 0;
    // The fields as written: p from the equation of state, Verlet's previous level.
    virtual ParticleFields fieldsForWrite() const = 0;

    virtual const RateEvaluator& evaluator() const = 0;
    virtual std::size_t size() const = 0;
    // For the log: "OpenMP, 2 threads", "CUDA, NVIDIA H100 ...".
    virtual std::string backendName() const = 0;
    // Where the time went (GPU: neighbour search, interactions, integration);
    // empty where the backend does not measure it.
    virtual std::string timingReport() const { return ""; }
    // What crossed the open boundaries so far (null without any).
    virtual const OpenBoundaryCounts* openBoundaryCounts() const { return nullptr; }
    // The fluid particle whose force or acoustic limit was the smallest at
    // the last rates, and the quantity that set it: for the message of a
    // collapsing time step.
    virtual std::string stepLimitingParticle() const = 0;
};

enum class DeviceChoice { cpu, cuda, automatic };

// "cpu", "cuda", "auto" (the dictionary and option spelling).
const std::vector<std::string>& deviceNames();
DeviceChoice deviceFromName(const std::string& name);

// The backend for the choice; auto takes CUDA when this build has it and a
// GPU is present. A FatalError explains a cuda choice that cannot be met.
std::unique_ptr<ParticleSystem> makeParticleSystem(ParticleFields fields, const SolverSettings& settings,
                                                   DeviceChoice device);

// What the set-up derives from the particles for the step's checks.
struct SystemBounds
{
    double hMax = 0;
    double hMin = 0;                  // at the start: the viscous limit of fixed steps
    double nuMax = 0;                 // largest kinematic viscosity (viscous step limit)
    double capillary = 0;             // sigma / smallest rho0 (surface tension's step limit)
    Vector allowedMin, allowedMax;    // escape box in non-periodic directions
};

// Checks the particles against the settings, adds Verlet's previous level
// on a fresh start and wraps positions into the periodic box.
SystemBounds prepareParticles(ParticleFields& f, const SolverSettings& settings);

// The neighbour search radius: the support at the largest h (h_var: also
// at h0) with the slack sphSchemes' neighbourListSkin (default 5 %). The
// slack lets the GPU's neighbour list filled at the start of a step serve
// its half step too (the particles move by far less than 2.5 % of the
// support in half a step), and under h_var it spares a second cell build
// in most steps. Both backends use the same radius, so that they sort the
// particles alike (doc/cuda.md). A period shorter than 2.5 slack radii
// takes the slack down to 0.4 of it.
double searchRadiusFor(const SolverSettings& settings, double support, double hMax);

// The viscous diffusion limit of Morris et al. 1997: 0.125 h^2 / nu.
inline double viscousStepLimit(double h, double nu) { return 0.125 * h * h / nu; }

// The step from the particles' smallest force and acoustic limits and the
// global ones (viscous, capillary, maxCo, maxDeltaT), naming what limited it.
// hMin 0 (a fixed step) takes the start's. viscousLimit, where given, gets
// the viscous limit (0 without laminar viscosity), limiting or not.
double combineStepLimits(const TimeStepLimits& limits, double dtForce, double dtAcoustic, double hMin,
                         const SystemBounds& bounds, std::string& limitedBy, double* viscousLimit = nullptr);

// The step after shortening for a write time, and what limited it.
StepReport adjustedStep(double dt, const std::string& limitedBy, const std::function<double(double)>& adjust,
                        double viscousLimit = 0);

// The fields with p from the equation of state of each particle's phase.
ParticleFields withPressureFromDensity(ParticleFields f, const SolverSettings& settings);

// The names of Verlet's previous level among the extra fields.
const char* verletPreviousVelocityName();
const char* verletPreviousDensityName();

// "Particle i (kind, phase, at x) ..." naming what sets its step limit: the
// fluid particle of the smallest Monaghan limit among h, ace, c, sigma.
std::string stepLimitingParticleMessage(const ParticleFields& f, const std::vector<double>& h,
                                        const std::vector<Vector>& ace, const std::vector<double>& c,
                                        const std::vector<double>& sigma);

// The FatalError message for particle s of `start` whose new state is bad.
std::string badParticleMessage(const ParticleFields& start, const SolverSettings& settings, std::size_t s,
                               const Vector& x, const Vector& u, double rho, const SystemBounds& bounds);

} // namespace sph
