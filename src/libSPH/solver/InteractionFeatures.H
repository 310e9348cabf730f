#pragma once
// The terms a case enables, as compile-time parameters of the particle
// loops: a disabled term is removed by `if constexpr`, so it costs nothing.
// Every supported combination is listed once, in RateEvaluatorList.H.
#include "CubicSplineKernel.H"
#include "LaminarViscosity.H"
#include "WendlandC2Kernel.H"
#include "WendlandC4Kernel.H"

#include <cstddef>
#include <string>
#include <type_traits>

namespace sph
{

// In the order of kernelNames() (SolverSettings.C): the keyword picks by index.
enum class KernelChoice { wendlandC2, cubicSpline, wendlandC4 };
// laminar*Corrected: the viscous sum divided by the kernel's own second
// moment, -dim / sum_j V_j r_ij . grad_i W_ij (see LaminarViscosity.H).
enum class ViscosityChoice { artificial, laminarHarmonic, laminarArithmetic, laminarHarmonicCorrected, laminarArithmeticCorrected };
enum class MomentumChoice { standard, multiphase };
enum class DiffusionChoice { none, molteni, fourtakas };
enum class BoundaryChoice { dynamic, noSlip };
// The arithmetic of the pair terms of the rates (the state, the positions,
// the multiphase passes and the integration stay in double).
enum class PrecisionChoice { doublePrecision, floatPrecision };

template<int Dim, KernelChoice K, class Real = double>
struct KernelOf;
template<int Dim, class Real> struct KernelOf<Dim, KernelChoice::wendlandC2, Real> { using type = WendlandC2Kernel<Dim, Real>; };
template<int Dim, class Real> struct KernelOf<Dim, KernelChoice::cubicSpline, Real> { using type = CubicSplineKernel<Dim, Real>; };
template<int Dim, class Real> struct KernelOf<Dim, KernelChoice::wendlandC4, Real> { using type = WendlandC4Kernel<Dim, Real>; };

template<int Dim_, KernelChoice K_, ViscosityChoice V_, MomentumChoice M_, DiffusionChoice D_, BoundaryChoice B_,
         PrecisionChoice P_ = PrecisionChoice::doublePrecision>
struct Features
{
    static constexpr int dim = Dim_;
    static constexpr KernelChoice kernel = K_;
    static constexpr ViscosityChoice viscosity = V_;
    static constexpr MomentumChoice momentum = M_;
    static constexpr DiffusionChoice diffusion = D_;
    static constexpr BoundaryChoice boundary = B_;
    static constexpr PrecisionChoice precision = P_;
    using Real = std::conditional_t<P_ == PrecisionChoice::floatPrecision, float, double>;
    using Kernel = typename KernelOf<Dim_, K_>::type;            // double: passes, walls, sampling
    using PairKernel = typename KernelOf<Dim_, K_, Real>::type;  // the rates' pair terms

    static constexpr bool laminar = V_ != ViscosityChoice::artificial;
    static constexpr ViscosityMean mean =
        V_ == ViscosityChoice::laminarArithmetic || V_ == ViscosityChoice::laminarArithmeticCorrected
            ? ViscosityMean::arithmetic : ViscosityMean::harmonic;
    static constexpr bool laplacianCorrection =
        V_ == ViscosityChoice::laminarHarmonicCorrected || V_ == ViscosityChoice::laminarArithmeticCorrected;
};

// The one list of supported combinations, by index: viscosity (5) x
// momentum (2) x density diffusion (3) x boundary (2) for each dimension and
// kernel, in double and in float pair arithmetic. The OpenMP loops
// (RateEvaluatorList.H) and the CUDA kernels (backends/cuda) are
// instantiated from it.
inline constexpr std::size_t nCombinationsPerKernel = 120;

template<int Dim, KernelChoice K, std::size_t I>
using FeaturesAt = Features<Dim, K, static_cast<ViscosityChoice>((I % 60) / 12), static_cast<MomentumChoice>((I / 6) % 2),
                            static_cast<DiffusionChoice>((I / 2) % 3), static_cast<BoundaryChoice>(I % 2),
                            static_cast<PrecisionChoice>(I / 60)>;

// A build of one combination alone (cmake -DSPH_ONLY_VARIANT=dim,kernel,index,
// the kernel as its KernelChoice number, the index as FeaturesAt's;
// benchmarks/variantCost): the loops of every other combination are not
// compiled, so that a run of that combination can be timed against the
// same run of the full build, which carries the whole list.
#ifdef SPH_ONLY_VARIANT_INDEX
static_assert(SPH_ONLY_VARIANT_INDEX >= 0 && SPH_ONLY_VARIANT_INDEX < nCombinationsPerKernel,
              "SPH_ONLY_VARIANT: the index counts the combinations of one dimension and kernel");
#endif
template<int Dim, KernelChoice K, std::size_t I>
constexpr bool isCompiledCombination()
{
#ifdef SPH_ONLY_VARIANT_INDEX
    return Dim == SPH_ONLY_VARIANT_DIM && static_cast<int>(K) == SPH_ONLY_VARIANT_KERNEL && I == SPH_ONLY_VARIANT_INDEX;
#else
    return true;
#endif
}

// Names as the dictionaries spell them (also used in the log).
const char* kernelName(KernelChoice k);
const char* viscosityName(ViscosityChoice v);
const char* momentumName(MomentumChoice m);
const char* diffusionName(DiffusionChoice d);
const char* boundaryName(BoundaryChoice b);
const char* precisionName(PrecisionChoice p);

struct FeatureKey
{
    int dim = 2;
    KernelChoice kernel = KernelChoice::wendlandC2;
    ViscosityChoice viscosity = ViscosityChoice::laminarHarmonic;
    MomentumChoice momentum = MomentumChoice::standard;
    DiffusionChoice diffusion = DiffusionChoice::none;
    BoundaryChoice boundary = BoundaryChoice::dynamic;
    PrecisionChoice precision = PrecisionChoice::doublePrecision;

    bool operator==(const FeatureKey& o) const
    {
        return dim == o.dim && kernel == o.kernel && viscosity == o.viscosity && momentum == o.momentum
            && diffusion == o.diffusion && boundary == o.boundary && precision == o.precision;
    }
    // "2D wendlandC2 laminar(harmonic) standard diffusion:none boundary:noSlip"
    std::string name() const;
};

template<class F>
FeatureKey featureKeyOf()
{
    return FeatureKey{F::dim, F::kernel, F::viscosity, F::momentum, F::diffusion, F::boundary, F::precision};
}

} // namespace sph
