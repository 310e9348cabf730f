#pragma once
// The particles and what moves them: equation of state, wall model, particle
// interactions (through the RateEvaluator compiled for the case), body
// forces, the time-step limits and the time schemes (symplectic, Verlet).
#include "CellList.H"
#include "OpenBoundaries.H"
#include "ParticleSystem.H"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sph
{

class SPHSystem final : public ParticleSystem
{
public:
    SPHSystem(ParticleFields fields, const SolverSettings& settings);

    // Advances one step of the time scheme. adjustForWrite may shorten the
    // step so that it lands on a write time. Throws FatalError (the state
    // stays at the start of the step) on a NaN or a particle escaping.
    StepReport step(long index, double t, const TimeStepLimits& limits,
                    const std::function<double(double)>& adjustForWrite) override;

    const ParticleFields& fields() const override { return f_; }
    // The fields as written: p from the equation of state, Verlet's previous level.
    ParticleFields fieldsForWrite() const override;

    const RateEvaluator& evaluator() const override { return *evaluator_; }
    const SolverSettings& settings() const { return settings_; }
    std::size_t size() const override { return f_.size(); }
    std::string backendName() const override;
    std::string stepLimitingParticle() const override;

    // The kernel support radius at the largest h.
    double searchRadius() const;

    const OpenBoundaryCounts* openBoundaryCounts() const override
    {
        return open_.empty() ? nullptr : &open_.totals();
    }

    // Smallest time step the limits allow now (for the log before a run).
    double stableDeltaT(const TimeStepLimits& limits, std::string* limitedBy = nullptr);

private:
    // The equation of state at rho (p_, c_) and the inputs of the pair loops.
    RateInputs stateInputs(const std::vector<Vector>& x, const std::vector<Vector>& u, const std::vector<double>& rho);
    void evaluate(const std::vector<Vector>& x, const std::vector<Vector>& u, std::vector<double>& rho);
    double deltaT(const TimeStepLimits& limits, std::string& limitedBy, double* viscousLimit = nullptr) const;
    // Rates at the current state and the step they allow (both schemes start so).
    StepReport ratesAndDeltaT(const TimeStepLimits& limits, const std::function<double(double)>& adjust);
    void reorderByCell();
    // Open boundaries, on the sorted particles: the buffer particles' density
    // and velocity from the fluid at time t.
    void updateBuffers(double t);
    // Multiphase model, once per step on the sorted particles: h from the
    // pilot density (eqs. 17-20), then grad C and div r for shifting.
    void updateSmoothingLength();
    void shiftingGradient();
    // Eq. 15's extra term for particle s over a step dt (zero without shifting).
    Vector shift(std::size_t s, double dt) const;
    // The velocity change that goes with a shift dr (zero without correctVelocity).
    Vector shiftVelocityChange(std::size_t s, const Vector& dr) const;
    // XSPH's part of particle s's displacement over a step dt (zero without it).
    Vector xsphShift(std::size_t s, double dt) const;
    void check(const std::vector<Vector>& x, const std::vector<Vector>& u, const std::vector<double>& rho) const;
    StepReport symplectic(const TimeStepLimits& limits, const std::function<double(double)>& adjust);
    StepReport verlet(long index, const TimeStepLimits& limits, const std::function<double(double)>& adjust);
    // Both schemes write the next state into xNew_, uNew_, rhoNew_ and then
    // take it only once it is checked (Verlet also keeps the current level).
    void resizeNewState();
    void acceptNewState(std::vector<Vector>* uPrevious, std::vector<double>* rhoPrevious);

    SolverSettings settings_;
    ParticleFields f_;
    std::unique_ptr<RateEvaluator> evaluator_;
    CellList cells_;
    bool cellsMatchPositions_ = false;  // cells_ built for f_.position as it is now
    SystemBounds bounds_;
    OpenBoundaryTransfer open_;
    std::vector<int> zoneOf_;  // the open-boundary zone of each buffer particle, else -1
    double hMax_ = 0;
    double cellRadius_ = 0;  // the radius cells_ was built for

    // scratch for an evaluation
    std::vector<double> p_, c_;
    std::vector<double> pGauge_;  // p - p_b (backgroundPressure)
    std::vector<Vector> uViscous_, ace_;
    std::vector<double> arho_, sigma_;
    // multiphase model scratch
    std::vector<double> rhoHat_, divR_;
    std::vector<Vector> gradC_, interfaceNormal_, xsph_;
    std::vector<VelocityGradient> gradU_;
    std::vector<Vector> colourGradient_;  // surface tension
    // scratch for the schemes
    std::vector<Vector> xHalf_, uHalf_, xNew_, uNew_;
    std::vector<double> rhoHalf_, rhoNew_;
};

} // namespace sph
