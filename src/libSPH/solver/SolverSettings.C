#include "SolverSettings.H"
#include "OpenBoundaries.H"
#include "TaitEquationOfState.H"
#include "error.H"
#include "fileOps.H"
#include "reportUnusedKeys.H"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace sph
{

const std::vector<std::string>& kernelNames()
{
    static const std::vector<std::string> n{"wendlandC2", "cubicSpline", "wendlandC4"};
    return n;
}

const std::vector<std::string>& timeSchemeNames()
{
    static const std::vector<std::string> n{"symplectic", "verlet"};
    return n;
}

Vector readUniformVector(const std::string& path, const DimensionSet& dims)
{
    const Dictionary d = Dictionary::read(path);
    if (d.found("dimensions"))
    {
        const DimensionSet given = d.get<DimensionSet>("dimensions");
        if (given != dims)
        {
            d.fatal("dimensions", "Dimensions " + given.str() + " in " + path + " are not those of an acceleration "
                                      + dims.str());
        }
    }
    return d.get<Vector>("value");
}

template<class E>
static E choose(const Dictionary& d, const std::string& key, const std::vector<std::string>& names,
                const std::string& deflt)
{
    const std::string w = d.getChoiceOrDefault(key, names, deflt);
    return static_cast<E>(std::find(names.begin(), names.end(), w) - names.begin());
}

// shifting {...} and smoothingLength {...}; the free-surface threshold's
// default needs the dimension, set once constant/domain is read.
static void readDistributionModels(const Dictionary& schemes, SolverSettings& s)
{
    const auto positive = [](const double& v) { return v > 0; };
    if (const Dictionary* d = schemes.findDict("shifting"))
    {
        s.shifting = d->getChoiceOrDefault("type", {"none", "fickian"}, "none") == "fickian";
        if (s.shifting)
        {
            ShiftingCoefficients& k = s.shiftingCoeffs;
            k.A = d->getCheckOrDefault<double>("coefficient", 2, positive, "positive (the paper's K = -2 is 2 here)");
            k.maxDisplacement = d->getCheckOrDefault<double>("maxDisplacement", 0.1, positive, "positive, in units of h");
            k.freeSurfaceThreshold = d->getCheckOrDefault<double>(
                "freeSurfaceThreshold", -1, [](const double& v) { return v >= 0 && v <= 3; }, "between 0 and 3");
            k.tangentialAtInterface = d->getChoiceOrDefault("interface", {"none", "tangential"}, "none") == "tangential";
            k.correctVelocity = d->getOrDefault<bool>("correctVelocity", false);
        }
    }
    if (const Dictionary* d = schemes.findDict("advectionVelocity"))
    {
        s.xsph = d->getChoiceOrDefault("type", {"particle", "xsph"}, "particle") == "xsph";
        if (s.xsph)
        {
            s.xsphEpsilon = d->getCheckOrDefault<double>(
                "epsilon", 0.5, [](const double& v) { return v > 0 && v <= 1; }, "in (0, 1]");
        }
    }
    if (const Dictionary* d = schemes.findDict("surfaceTension"))
    {
        s.surfaceTension = d->getChoiceOrDefault("type", {"none", "csf"}, "none") == "csf";
        if (s.surfaceTension)
        {
            s.surfaceTensionSigma = d->getCheck<double>("sigma", [](const double& v) { return v >= 0; },
                                                        "zero or positive (N/m)");
        }
    }
    if (const Dictionary* d = schemes.findDict("smoothingLength"))
    {
        s.variableSmoothingLength = d->getChoiceOrDefault("type", {"constant", "variable"}, "constant") == "variable";
        if (s.variableSmoothingLength)
        {
            SmoothingLengthCoefficients& c = s.smoothingLengthCoeffs;
            c.k = d->getCheckOrDefault<double>("k", 1, positive, "positive");
            c.epsilon = d->getCheckOrDefault<double>(
                "epsilon", 0.1, [](const double& v) { return v >= 0 && v <= 1; }, "between 0 and 1");
            c.lambdaMin = d->getCheckOrDefault<double>(
                "lambdaMin", 0.5, [](const double& v) { return v > 0 && v <= 1; }, "in (0, 1]");
            c.lambdaMax = d->getCheckOrDefault<double>(
                "lambdaMax", 2, [](const double& v) { return v >= 1 && v <= 3; }, "in [1, 3]");
        }
    }
}

// constant/openBoundaries (optional): the inlet and outlet zones. Their
// U, p and rho are for sphParticles, which fills the buffers.
static void readOpenBoundaryZones(const std::string& caseDir, SolverSettings& s)
{
    const std::string path = openBoundariesPath(caseDir);
    if (!isFile(path))
    {
        return;
    }
    const Dictionary dict = Dictionary::read(path);
    const double support = 2;  // both kernels: W vanishes beyond 2h
    const OpenBoundarySet set = readOpenBoundaries(dict, s.dimensions, s.dp, support * s.h0, s.phaseNames);
    const char* axes = "xyz";
    for (std::size_t z = 0; z < set.size(); ++z)
    {
        for (const char* key : {"U", "p", "rho"})
        {
            set.dicts[z]->markUsed(key);
        }
        for (int a = 0; a < 3; ++a)
        {
            if (s.periodic.periodic[static_cast<std::size_t>(a)] && std::abs(set.zones[z].normal[a]) > 1e-12)
            {
                set.dicts[z]->fatal("normal", "Open boundary '" + set.names[z] + "' faces the periodic direction "
                                                  + std::string(1, axes[a]) + ": an open boundary needs a non-periodic one");
            }
        }
    }
    s.openBoundaryTransferInterval = dict.getCheckOrDefault<int>(
        "transferInterval", 10, [](const int& n) { return n > 0; }, "a positive number of steps");
    reportUnusedKeys(std::cout, dict);
    s.openBoundaries = set.zones;
    s.openBoundaryNames = set.names;
}

// What the background pressure cannot be combined with: the no-slip walls'
// and the open boundaries' extrapolations of the fluid pressure take the whole
// pressure (not its departure from p_b), and along a periodic direction of g
// p_b would jump at the period.
static void checkBackgroundPressure(const Dictionary& d, SolverSettings& s)
{
    if (s.features.boundary != BoundaryChoice::dynamic)
    {
        d.fatal("type", "backgroundPressure needs boundary { type dynamic; }: the noSlip walls extrapolate the whole "
                        "fluid pressure");
    }
    if (!s.openBoundaries.empty())
    {
        d.fatal("type", "backgroundPressure does not work with open boundaries (constant/openBoundaries): their "
                        "buffers extrapolate the whole fluid pressure");
    }
    const char* axes = "xyz";
    for (int a = 0; a < 3; ++a)
    {
        if (s.periodic.periodic[static_cast<std::size_t>(a)] && (s.background.rhoRef > 0 || s.background.rhoLower > 0)
            && std::abs(s.g[a]) > 0)
        {
            d.fatal("referenceDensity", std::string("backgroundPressure: g has a component along the periodic direction ")
                                            + axes[a] + ", where a hydrostatic background would jump at the period");
        }
    }
    s.background.g = s.g;
    if (s.background.layered && !(dot(s.g, s.background.lowerStart - s.background.origin) > 0))
    {
        d.subDict("lower").fatal("start", "backgroundPressure: the lower layer's start must lie below the origin "
                                          "(further along g)");
    }
}

SolverSettings SolverSettings::read(const std::string& caseDir, const PhaseProperties& phaseProperties)
{
    SolverSettings s;
    const Dictionary schemes = Dictionary::read(caseDir + "/system/sphSchemes");
    s.features.kernel = choose<KernelChoice>(schemes, "kernel", kernelNames(), "wendlandC2");
    s.timeScheme = choose<TimeScheme>(schemes, "timeScheme", timeSchemeNames(), "symplectic");
    s.verletCorrectorInterval = schemes.getCheckOrDefault<int>(
        "verletCorrectorInterval", 40, [](const int& n) { return n > 0; }, "a positive number of steps");
    s.features.momentum = choose<MomentumChoice>(schemes, "momentum", {"standard", "multiphase"}, "standard");
    s.features.precision = choose<PrecisionChoice>(schemes, "precision", {"double", "float"}, "double");
    s.neighbourList = schemes.getOrDefault<bool>("neighbourList", true);
    s.neighbourListSkin = schemes.getCheckOrDefault<double>(
        "neighbourListSkin", 0.05, [](const double& v) { return v >= 0 && v <= 1; },
        "between 0 and 1 (a fraction of the kernel's support)");
    s.neighbourListReuse = schemes.getOrDefault<bool>("neighbourListReuse", false);

    const Dictionary& visc = schemes.subDict("viscosity");
    const std::string vtype = visc.getChoice("type", {"artificial", "laminar"});
    if (vtype == "artificial")
    {
        s.features.viscosity = ViscosityChoice::artificial;
        s.artificialAlpha = visc.getCheck<double>("alpha", [](const double& a) { return a >= 0; }, "zero or positive");
    }
    else
    {
        const std::string mean = visc.getChoiceOrDefault("interfaceMean", {"harmonic", "arithmetic"}, "harmonic");
        const bool corrected = visc.getOrDefault<bool>("laplacianCorrection", false);
        if (mean == "harmonic")
        {
            s.features.viscosity = corrected ? ViscosityChoice::laminarHarmonicCorrected : ViscosityChoice::laminarHarmonic;
        }
        else
        {
            s.features.viscosity = corrected ? ViscosityChoice::laminarArithmeticCorrected : ViscosityChoice::laminarArithmetic;
        }
    }

    if (const Dictionary* dd = schemes.findDict("densityDiffusion"))
    {
        s.features.diffusion = choose<DiffusionChoice>(*dd, "type", {"none", "molteni", "fourtakas"}, "none");
        if (s.features.diffusion != DiffusionChoice::none)
        {
            s.densityDiffusionDelta =
                dd->getCheck<double>("delta", [](const double& v) { return v >= 0 && v <= 1; }, "between 0 and 1");
        }
    }
    // No boundary sub-dictionary: dynamic boundary particles, as sphSample assumes too.
    if (const Dictionary* bnd = schemes.findDict("boundary"))
    {
        s.features.boundary = choose<BoundaryChoice>(*bnd, "type", {"dynamic", "noSlip"}, "dynamic");
    }
    const Dictionary* background = schemes.findDict("backgroundPressure");
    if (background)
    {
        s.backgroundPressure = background->getChoiceOrDefault("type", {"none", "hydrostatic"}, "none") == "hydrostatic";
        if (s.backgroundPressure)
        {
            s.background.level = background->getOrDefault<double>("level", 0);
            s.background.rhoRef = background->getCheck<double>(
                "referenceDensity", [](const double& v) { return v >= 0; }, "zero or positive (kg/m^3)");
            s.background.origin = background->getOrDefault<Vector>("origin", Vector());
            if (const Dictionary* lower = background->findDict("lower"))
            {
                s.background.layered = true;
                s.background.lowerStart = lower->get<Vector>("start");
                s.background.rhoLower = lower->getCheck<double>(
                    "referenceDensity", [](const double& v) { return v >= 0; }, "zero or positive (kg/m^3)");
            }
        }
    }
    readDistributionModels(schemes, s);
    reportUnusedKeys(std::cout, schemes);
    reportUnusedKeys(std::cout, phaseProperties.dict());

    // constant/domain, written by sphParticles
    const std::string domainPath = caseDir + "/constant/domain";
    if (!isFile(domainPath))
    {
        throw FatalError("Cannot find " + domainPath + ": generate the particles with sphParticles first");
    }
    const Dictionary domain = Dictionary::read(domainPath);
    s.dimensions = domain.getCheck<int>("dimensions", [](const int& d) { return d == 2 || d == 3; }, "2 or 3");
    s.features.dim = s.dimensions;
    if (s.shiftingCoeffs.freeSurfaceThreshold < 0)
    {
        // DualSPHysics' ShiftTFS values: div r is 2 (3) inside the fluid.
        s.shiftingCoeffs.freeSurfaceThreshold = s.dimensions == 2 ? 1.5 : 2.75;
    }
    s.dp = domain.get<double>("dp");
    s.h0 = domain.get<double>("h0");
    s.domainMin = domain.get<Vector>("min");
    s.domainMax = domain.get<Vector>("max");
    s.periodic.min = s.domainMin;
    s.periodic.max = s.domainMax;
    for (const auto& axis : domain.getOrDefault<std::vector<std::string>>("periodic", {}))
    {
        const int a = axis == "x" ? 0 : (axis == "y" ? 1 : (axis == "z" ? 2 : -1));
        if (a < 0)
        {
            domain.fatal("periodic", "Unknown periodic direction '" + axis + "'");
        }
        s.periodic.periodic[static_cast<std::size_t>(a)] = true;
    }

    s.g = readUniformVector(caseDir + "/constant/g", dimensions::acceleration);
    const std::string bodyForcePath = caseDir + "/constant/bodyForce";
    if (isFile(bodyForcePath))
    {
        s.bodyForce = readUniformVector(bodyForcePath, dimensions::acceleration);
    }

    // Phases: B and c0 from the equation of state of phaseProperties; viscosity as rho0 nu.
    if (phaseProperties.size() > static_cast<std::size_t>(PhaseTable::maxPhases))
    {
        phaseProperties.dict().fatal("phases", "At most " + std::to_string(PhaseTable::maxPhases) + " phases are supported");
    }
    s.phases.n = static_cast<int>(phaseProperties.size());
    for (std::size_t i = 0; i < phaseProperties.size(); ++i)
    {
        const Phase& p = phaseProperties[i];
        const Dictionary& pd = phaseProperties.dict().subDict(p.name);
        if (p.c0 <= 0)
        {
            pd.lookupEntry("c0");  // "keyword c0 is undefined" with file and line
        }
        PhaseConstants& c = s.phases.phase[i];
        c.rho0 = p.rho0;
        c.gamma = p.gamma;
        c.c0 = p.c0;
        c.B = p.B;  // from the phases' equation of state (PhaseProperties)
        if (s.features.viscosity != ViscosityChoice::artificial)
        {
            if (!pd.found("nu"))
            {
                pd.lookupEntry("nu");
            }
            c.mu = p.rho0 * p.nu;
        }
        c.alpha = p.alpha >= 0 ? p.alpha : s.artificialAlpha;
        s.phaseNames.push_back(p.name);
    }
    if (s.surfaceTension && s.phases.n < 2)
    {
        schemes.subDict("surfaceTension").fatal("type", "Surface tension acts between phases: constant/phaseProperties "
                                                        "defines only one");
    }
    readOpenBoundaryZones(caseDir, s);
    if (s.backgroundPressure)
    {
        checkBackgroundPressure(*background, s);
    }
    return s;
}

void SolverSettings::print(std::ostream& os) const
{
    os << "Schemes:\n"
       << "    kernel            " << kernelName(features.kernel) << '\n'
       << "    timeScheme        " << timeSchemeNames()[static_cast<std::size_t>(timeScheme)] << '\n'
       << "    momentum          " << momentumName(features.momentum) << (features.momentum == MomentumChoice::standard ? " (eq. 8)" : " (eq. 12)") << '\n'
       << "    viscosity         " << viscosityName(features.viscosity);
    if (features.viscosity == ViscosityChoice::artificial)
    {
        os << ", alpha " << artificialAlpha;
    }
    os << '\n'
       << "    densityDiffusion  " << diffusionName(features.diffusion);
    if (features.diffusion != DiffusionChoice::none)
    {
        os << ", delta " << densityDiffusionDelta;
    }
    os << '\n'
       << "    boundary          " << boundaryName(features.boundary) << '\n'
       << "    precision         " << precisionName(features.precision)
       << (features.precision == PrecisionChoice::floatPrecision ? " (pair terms; state and positions in double)" : "")
       << '\n'
       << "    neighbourList     " << (neighbourList ? "yes (the CUDA backend's pair loops walk lists)" : "no")
       << ", skin " << neighbourListSkin << " of the support"
       << (neighbourList && neighbourListReuse ? ", lists reused over steps" : "") << '\n'
       << "    backgroundPressure ";
    if (backgroundPressure)
    {
        os << "hydrostatic, p_b = " << background.level << " + " << background.rhoRef << " g.(x - (" << background.origin.x << " "
           << background.origin.y << " " << background.origin.z << "))";
        if (background.layered)
        {
            os << ", continued with " << background.rhoLower << " below (" << background.lowerStart.x << " "
               << background.lowerStart.y << " " << background.lowerStart.z << ")";
        }
        os << " split off the momentum equation's pressure";
    }
    else
    {
        os << "none";
    }
    os << '\n'
       << "    shifting          ";
    if (shifting)
    {
        os << "fickian (eqs. 14-16), coefficient " << shiftingCoeffs.A << ", maxDisplacement "
           << shiftingCoeffs.maxDisplacement << " h, freeSurfaceThreshold " << shiftingCoeffs.freeSurfaceThreshold
           << (shiftingCoeffs.tangentialAtInterface ? ", tangential at interfaces" : "")
           << (shiftingCoeffs.correctVelocity ? ", velocity corrected to the new place" : "");
    }
    else
    {
        os << "none";
    }
    os << "\n    advectionVelocity ";
    if (xsph)
    {
        os << "xsph (Monaghan 1989), epsilon " << xsphEpsilon;
        if (!openBoundaries.empty())
        {
            // doc/validation.md, oil-water pipe: "XSPH with open boundaries"
            os << "\n    --> FOAM Warning : xsph with open boundaries: in the oil-water pipe epsilon 1 failed within "
                  "0.3 s (the acoustic swing between inlets and outlet grew until particles leaked through the "
                  "walls); epsilon 0.5 and particle ran steadily";
        }
    }
    else
    {
        os << "particle";
    }
    os << "\n    smoothingLength   ";
    if (variableSmoothingLength)
    {
        const SmoothingLengthCoefficients& c = smoothingLengthCoeffs;
        os << "variable (eqs. 17-22), k " << c.k << ", epsilon " << c.epsilon << ", lambda in [" << c.lambdaMin
           << ", " << c.lambdaMax << "]";
    }
    else
    {
        os << "constant";
    }
    os << "\n    surfaceTension    ";
    if (surfaceTension)
    {
        os << "csf (Morris 2000), sigma " << surfaceTensionSigma << " N/m between " << phaseNames.front()
           << " and the other phases";
    }
    else
    {
        os << "none";
    }
    os << '\n'
       << "Domain: " << dimensions << "-D, dp " << dp << ", h0 " << h0 << ", periodic in";
    const char* axes = "xyz";
    bool any = false;
    for (int a = 0; a < 3; ++a)
    {
        if (periodic.periodic[static_cast<std::size_t>(a)])
        {
            os << ' ' << axes[a];
            any = true;
        }
    }
    os << (any ? "" : " none") << '\n'
       << "g " << "(" << g.x << " " << g.y << " " << g.z << "), body force (" << bodyForce.x << " " << bodyForce.y << " "
       << bodyForce.z << ")\nPhases:\n";
    for (int i = 0; i < phases.n; ++i)
    {
        const PhaseConstants& c = phases[i];
        os << "    " << phaseNames[static_cast<std::size_t>(i)] << ": rho0 " << c.rho0 << ", c0 " << c.c0 << ", gamma "
           << c.gamma << ", B " << c.B << ", mu " << c.mu << ", alpha " << c.alpha << '\n';
    }
    if (!openBoundaries.empty())
    {
        os << "Open boundaries (particles transferred at the planes every " << openBoundaryTransferInterval
           << " steps):\n";
    }
    for (std::size_t z = 0; z < openBoundaries.size(); ++z)
    {
        const OpenBoundaryZone& b = openBoundaries[z];
        const Vector& o = b.origin;
        const Vector& n = b.normal;
        os << "    " << openBoundaryNames[z] << ": " << (b.type == OpenBoundaryType::inlet ? "inlet" : "outlet")
           << ", origin (" << o.x << " " << o.y << " " << o.z << "), outward normal (" << n.x << " " << n.y << " " << n.z
           << "), width " << 2 * b.halfWidth1;
        if (dimensions == 3)
        {
            os << " x " << 2 * b.halfWidth2;
        }
        os << ", buffer depth " << b.depth << ", phase " << phaseNames[static_cast<std::size_t>(b.phase)];
        if (b.type == OpenBoundaryType::inlet)
        {
            os << ", pressure extrapolated, velocity prescribed";
            if (b.rampTime > 0)
            {
                os << " (ramped over " << b.rampTime << " s)";
            }
        }
        else
        {
            if (b.extrapolatePressure)
            {
                os << ", pressure and velocity extrapolated";
            }
            else
            {
                os << ", pressure " << b.pressure << (b.hydrostatic ? " + hydrostatic" : "") << ", velocity extrapolated";
            }
        }
        os << '\n';
    }
}

} // namespace sph
