#pragma once
// The terms a case enables, as compile-time parameters of the particle
// loops: a disabled term is removed by `if constexpr`, so it costs nothing.
// Every supported combination is listed once, in RateEvaluatorList.H.
#include "CubicSplineKernel.H"
#include "LaminarViscosity.H"
#include "WendlandC2Kernel.H"

#include <cstddef>
#include <string>

namespace sph
{

enum class KernelChoice { wendlandC2, cubicSpline };
// laminar*Corrected: the viscous sum divided by the kernel's own second
// moment, -dim / sum_j V_j r_ij . grad_i W_ij (see LaminarViscosity.H).
enum class ViscosityChoice { artificial, laminarHarmonic, laminarArithmetic, laminarHarmonicCorrected, laminarArithmeticCorrected };
enum class MomentumChoice { standard, multiphase };
enum class DiffusionChoice { none, molteni, fourtakas };
enum class BoundaryChoice { dynamic, noSlip };

template<int Dim, KernelChoice K>
struct KernelOf;
template<int Dim> struct KernelOf<Dim, KernelChoice::wendlandC2> { using type = WendlandC2Kernel<Dim>; };
template<int Dim> struct KernelOf<Dim, KernelChoice::cubicSpline> { using type = CubicSplineKernel<Dim>; };

template<int Dim_, KernelChoice K_, ViscosityChoice V_, MomentumChoice M_, DiffusionChoice D_, BoundaryChoice B_>
struct Features
{
    static constexpr int dim = Dim_;
    static constexpr KernelChoice kernel = K_;
    static constexpr ViscosityChoice viscosity = V_;
    static constexpr MomentumChoice momentum = M_;
    static constexpr DiffusionChoice diffusion = D_;
    static constexpr BoundaryChoice boundary = B_;
    using Kernel = typename KernelOf<Dim_, K_>::type;

    static constexpr bool laminar = V_ != ViscosityChoice::artificial;
    static constexpr ViscosityMean mean =
        V_ == ViscosityChoice::laminarArithmetic || V_ == ViscosityChoice::laminarArithmeticCorrected
            ? ViscosityMean::arithmetic : ViscosityMean::harmonic;
    static constexpr bool laplacianCorrection =
        V_ == ViscosityChoice::laminarHarmonicCorrected || V_ == ViscosityChoice::laminarArithmeticCorrected;
};

// The one list of supported combinations, by index: viscosity (5) x
// momentum (2) x density diffusion (3) x boundary (2) for each dimension and
// kernel. The OpenMP loops (RateEvaluatorList.H) and the CUDA kernels
// (backends/cuda) are instantiated from it.
inline constexpr std::size_t nCombinationsPerKernel = 60;

template<int Dim, KernelChoice K, std::size_t I>
using FeaturesAt = Features<Dim, K, static_cast<ViscosityChoice>(I / 12), static_cast<MomentumChoice>((I / 6) % 2),
                            static_cast<DiffusionChoice>((I / 2) % 3), static_cast<BoundaryChoice>(I % 2)>;

// Names as the dictionaries spell them (also used in the log).
const char* kernelName(KernelChoice k);
const char* viscosityName(ViscosityChoice v);
const char* momentumName(MomentumChoice m);
const char* diffusionName(DiffusionChoice d);
const char* boundaryName(BoundaryChoice b);

struct FeatureKey
{
    int dim = 2;
    KernelChoice kernel = KernelChoice::wendlandC2;
    ViscosityChoice viscosity = ViscosityChoice::laminarHarmonic;
    MomentumChoice momentum = MomentumChoice::standard;
    DiffusionChoice diffusion = DiffusionChoice::none;
    BoundaryChoice boundary = BoundaryChoice::dynamic;

    bool operator==(const FeatureKey& o) const
    {
        return dim == o.dim && kernel == o.kernel && viscosity == o.viscosity && momentum == o.momentum
            && diffusion == o.diffusion && boundary == o.boundary;
    }
    // "2D wendlandC2 laminar(harmonic) standard diffusion:none boundary:noSlip"
    std::string name() const;
};

template<class F>
FeatureKey featureKeyOf()
{
    return FeatureKey{F::dim, F::kernel, F::viscosity, F::momentum, F::diffusion, F::boundary};
}

} // namespace sph
