#include "InteractionFeatures.H"

namespace sph
{

const char* kernelName(KernelChoice k)
{
    switch (k)
    {
        case KernelChoice::wendlandC2: return "wendlandC2";
        case KernelChoice::cubicSpline: return "cubicSpline";
        case KernelChoice::wendlandC4: return "wendlandC4";
    }
    return "?";
}

const char* viscosityName(ViscosityChoice v)
{
    switch (v)
    {
        case ViscosityChoice::artificial: return "artificial";
        case ViscosityChoice::laminarHarmonic: return "laminar (harmonic interface mean)";
        case ViscosityChoice::laminarArithmetic: return "laminar (arithmetic interface mean)";
        case ViscosityChoice::laminarHarmonicCorrected: return "laminar (harmonic interface mean, Laplacian corrected)";
        case ViscosityChoice::laminarArithmeticCorrected: return "laminar (arithmetic interface mean, Laplacian corrected)";
    }
    return "?";
}

const char* momentumName(MomentumChoice m) { return m == MomentumChoice::standard ? "standard" : "multiphase"; }

const char* diffusionName(DiffusionChoice d)
{
    return d == DiffusionChoice::none ? "none" : (d == DiffusionChoice::molteni ? "molteni" : "fourtakas");
}

const char* boundaryName(BoundaryChoice b) { return b == BoundaryChoice::dynamic ? "dynamic" : "noSlip"; }

const char* precisionName(PrecisionChoice p) { return p == PrecisionChoice::doublePrecision ? "double" : "float"; }

std::string FeatureKey::name() const
{
    return std::to_string(dim) + "D kernel:" + kernelName(kernel) + " viscosity:" + viscosityName(viscosity)
        + " momentum:" + momentumName(momentum) + " densityDiffusion:" + diffusionName(diffusion)
        + " boundary:" + boundaryName(boundary) + " precision:" + precisionName(precision);
}

} // namespace sph
