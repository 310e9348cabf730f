#pragma once
// Everything the solver reads besides the particles: system/sphSchemes
// (numerics, selected by keyword), constant/phaseProperties, constant/g,
// the optional constant/bodyForce and constant/openBoundaries, and
// constant/domain (from sphParticles).
#include "BackgroundPressure.H"
#include "CellList.H"
#include "Dictionary.H"
#include "InteractionFeatures.H"
#include "OpenBoundaryZone.H"
#include "PhaseProperties.H"
#include "ParticleShifting.H"
#include "PhaseTable.H"
#include "VariableSmoothingLength.H"

#include <ostream>
#include <string>

namespace sph
{

enum class TimeScheme { symplectic, verlet };

struct SolverSettings
{
    FeatureKey features;
    TimeScheme timeScheme = TimeScheme::symplectic;
    int verletCorrectorInterval = 40;
    double densityDiffusionDelta = 0;
    double artificialAlpha = 0;

    // The CUDA backend's pair loops walk per-particle neighbour lists filled
    // from the cells at each build (doc/cuda.md); the OpenMP loops walk the cells.
    bool neighbourList = true;
    // The search radius's slack over the support (a fraction of it; both
    // backends, so that they sort alike), and whether the CUDA lists serve
    // later steps while no particle moved by more than half the slack
    // (doc/cuda.md, "Lists over several steps").
    double neighbourListSkin = 0.05;
    bool neighbourListReuse = false;

    // The multiphase model's particle-distribution terms (paper 2.2.3-2.2.4)
    bool shifting = false;
    ShiftingCoefficients shiftingCoeffs;
    bool variableSmoothingLength = false;
    SmoothingLengthCoefficients smoothingLengthCoeffs;

    // XSPH advection (XsphAdvection.H): an option the paper does not have.
    bool xsph = false;
    double xsphEpsilon = 0.5;

    // Surface tension (continuum surface force, SurfaceTension.H): an option
    // the paper does not have.
    bool surfaceTension = false;
    double surfaceTensionSigma = 0;  // N/m, between the first phase and the others

    Vector g;
    Vector bodyForce;

    // A hydrostatic background split off the momentum equation's pressure
    // (BackgroundPressure.H): an option the paper does not have.
    bool backgroundPressure = false;
    BackgroundPressure background;

    // constant/domain
    int dimensions = 2;
    double dp = 0;
    double h0 = 0;
    PeriodicBox periodic;
    Vector domainMin, domainMax;

    PhaseTable phases;
    std::vector<std::string> phaseNames;

    // constant/openBoundaries (optional): inlets and outlets
    std::vector<OpenBoundaryZone> openBoundaries;
    std::vector<std::string> openBoundaryNames;
    int openBoundaryTransferInterval = 10;  // steps between transfers at the planes

    static SolverSettings read(const std::string& caseDir, const PhaseProperties& phaseProperties);

    void print(std::ostream& os) const;
};

const std::vector<std::string>& kernelNames();
const std::vector<std::string>& timeSchemeNames();

// A file of constant/ holding "dimensions [...]; value (x y z);" (g, bodyForce).
Vector readUniformVector(const std::string& path, const DimensionSet& dims);

} // namespace sph
