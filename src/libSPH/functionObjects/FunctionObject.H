#pragma once
// Work done during a run beside the time loop (sampling, monitors), set up
// from the controlDict's "functions" dictionary as in OpenFOAM:
//
//   functions { profile { type sets; writeControl writeTime; ... } }
//
// An unknown type lists the valid ones.
#include "CellList.H"
#include "Dictionary.H"
#include "ParticleFields.H"

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace sph
{

// The run's fields as a function object sees them: fetched only when used,
// so that a step on which no function object samples does not copy the
// particles back from a GPU. Converts to const ParticleFields&.
class LazyFields
{
public:
    LazyFields(const ParticleFields& f) : direct_(&f) {}  // NOLINT: implicit, as a reference would be
    explicit LazyFields(std::function<const ParticleFields&()> get) : get_(std::move(get)) {}

    operator const ParticleFields&() const { return direct_ ? *direct_ : get_(); }

private:
    const ParticleFields* direct_ = nullptr;
    std::function<const ParticleFields&()> get_;
};

// What a function object sees of the run at the end of a step.
struct RunState
{
    LazyFields fields;
    double time;
    long index;
    std::string timeName;
    bool writeTime;           // the fields are written at this step
    std::string caseDir;
    int dimensions;
    // Kernel of the run, for interpolation: W(r, h) and its support in units of h.
    std::function<double(double r, double h)> kernelW;
    double kernelSupport;
    // Periodic directions of the case and their period (constant/domain):
    // sampling near one end of a periodic direction sees the other end.
    PeriodicBox periodic;
    // Walls of the no-slip model (Adami et al. 2012): the velocity near a
    // wall is sampled with the wall particles' mirrored velocities, the
    // field the model defines, so a point on the wall reads the wall speed.
    bool noSlipWalls = false;
    // Open boundaries: the cumulative mass through each zone's plane (null
    // without any) and which zones are inlets.
    const std::vector<double>* openBoundaryMass = nullptr;
    std::vector<bool> openBoundaryIsInlet{};
    // The solver's log, for what a function object reports (null: std::cout).
    std::ostream* log = nullptr;
};

class FunctionObject
{
public:
    explicit FunctionObject(std::string name) : name_(std::move(name)) {}
    virtual ~FunctionObject() = default;

    const std::string& name() const { return name_; }

    // Called after every step (and once for the start time).
    virtual void execute(const RunState& state) = 0;

    // Checks the set-up against the fields of the run without writing
    // anything (sphFoam -dry-run); a FatalIOError names the keyword.
    virtual void check(const RunState& state) const { (void)state; }

    // True when the function object wants the run to write and stop (a
    // steady state reached).
    virtual bool stopRequested() const { return false; }

private:
    std::string name_;
};

// Builds the function objects of controlDict.functions (none when absent).
// Every entry of "functions" must be a dictionary with a known "type"; an
// entry with "enabled false;" is skipped. Errors are FatalIOErrors at the
// offending keyword.
std::vector<std::unique_ptr<FunctionObject>> makeFunctionObjects(const Dictionary& controlDict);

const std::vector<std::string>& functionObjectTypes();

} // namespace sph
