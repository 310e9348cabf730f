#pragma once
// constant/phaseProperties: the fluids of a case and their constants.
//
//   phases (water oil);
//   water { rho0 [1 -3 0 0 0 0 0] 1000; nu [0 2 -1 0 0 0 0] 1e-6; c0 20; gamma 7; }
//
// rho0 is required; the rest are optional here and required by the models
// that use them (the solver checks).
//
//   equationOfState tait;             // each phase's B from its own c0 (eq. 11)
//   equationOfState multiphaseTait;   // eq. 13: every phase takes the B of the
//                                     // heaviest (from its c0), c0 = sqrt(B gamma / rho0)
#include "Dictionary.H"

#include <string>
#include <vector>

namespace sph
{

struct Phase
{
    std::string name;
    double rho0 = 0;
    double gamma = 7;
    double c0 = 0;      // 0 = not given
    double nu = 0;      // kinematic viscosity, 0 = not given
    double alpha = -1;  // artificial viscosity of this phase, -1 = not given
    double B = 0;       // Tait coefficient from the equation of state; 0 = no c0 to derive it
};

enum class EquationOfStateChoice { tait, multiphaseTait };

class PhaseProperties
{
public:
    explicit PhaseProperties(const Dictionary& dict);
    static PhaseProperties read(const std::string& caseDir);  // <case>/constant/phaseProperties

    const std::vector<Phase>& phases() const { return phases_; }
    std::size_t size() const { return phases_.size(); }
    const Phase& operator[](std::size_t i) const { return phases_[i]; }
    // -1 when unknown.
    int index(const std::string& name) const;
    std::vector<std::string> names() const;
    const Dictionary& dict() const { return dict_; }
    EquationOfStateChoice equationOfState() const { return eos_; }

private:
    void applyEquationOfState();

    Dictionary dict_;
    std::vector<Phase> phases_;
    EquationOfStateChoice eos_ = EquationOfStateChoice::tait;
};

} // namespace sph
