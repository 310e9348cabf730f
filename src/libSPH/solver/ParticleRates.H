#pragma once
// What the particle loops read and write, as plain pointers into the
// structure of arrays (one view struct rather than dozens of arguments).
#include "DensityDiffusionTerm.H"
#include "PhaseTable.H"
#include "SplitPosition.H"
#include "Vector.H"
#include "hostDevice.H"

#include <cstddef>
#include <type_traits>

namespace sph
{

struct RateInputs
{
    int n = 0;
    const Vector* x = nullptr;
    const Vector* u = nullptr;
    const double* rho = nullptr;
    const double* p = nullptr;
    const double* c = nullptr;      // sound speed
    const double* m = nullptr;
    const double* h = nullptr;
    const int* phase = nullptr;
    const int* kind = nullptr;
    const Vector* uViscous = nullptr;  // walls: the velocity the viscous term sees
};

// What the pair loops read of one particle, packed together: the loops
// read it for every neighbour, and one record is a cache line or two where
// eleven arrays are eleven (each backend packs RateInputs into these
// before a pass). The position keeps its accuracy: double in the double
// records; in the float ones split into two floats (SplitPosition.H: r_ij
// in float arithmetic, as accurate as the double difference rounded to
// float). The other fields are R: double, 96 bytes, for every pass;
// float, 64 bytes, for the rates of a float build, whose pair terms
// convert each field to float anyway (the same values, a third fewer bytes
// a neighbour gather waits for).
template<class R>
using PackedPosition = std::conditional_t<std::is_same_v<R, float>, SplitPosition, Vector>;

template<class R>
struct alignas(16) PackedParticleOf
{
    PackedPosition<R> x;
    R h;
    VectorT<R> u;
    R rho;
    R p;
    R c;
    R m;
    int phase;
    int kind;
};
using PackedParticle = PackedParticleOf<double>;
static_assert(sizeof(PackedParticleOf<double>) == 96 && sizeof(PackedParticleOf<float>) == 64,
              "whole 16-byte words, no padding");

template<class R = double>
SPH_HD inline PackedParticleOf<R> packParticle(const RateInputs& in, int i)
{
    return {PackedPosition<R>(in.x[i]),
            R(in.h[i]),
            vectorCast<R>(in.u[i]),
            R(in.rho[i]),
            R(in.p ? in.p[i] : 0.0),
            R(in.c ? in.c[i] : 0.0),
            R(in.m[i]),
            in.phase[i],
            in.kind[i]};
}

// Neighbour j's record in 16-byte loads on the GPU (the compiler left
// alone issues one 8-byte load per field: the pair loops wait on the L1
// for those gathers), words [first, last) of it into r; a plain copy on
// the host.
template<class R>
SPH_HD inline void loadPackedWords(const PackedParticleOf<R>* P, int j, int first, int last, PackedParticleOf<R>& r)
{
#ifdef __CUDA_ARCH__
    const double2* from = reinterpret_cast<const double2*>(P + j);
    double2* to = reinterpret_cast<double2*>(&r);
    for (int k = first; k < last; ++k)
    {
        to[k] = __ldg(from + k);
    }
#else
    (void)first, (void)last;
    r = P[j];
#endif
}

template<class R>
inline constexpr int packedWords = sizeof(PackedParticleOf<R>) / 16;

// The positions of packed particles, for NeighbourGrid::forEachNeighbour.
template<class R = double>
struct PackedPositions
{
    const PackedParticleOf<R>* p;
    SPH_HD const PackedPosition<R>& operator[](int j) const { return p[j].x; }
};
template<class R>
PackedPositions(const PackedParticleOf<R>*) -> PackedPositions<R>;

// Positions for forEachNeighbour that keep what they load: the walk reads
// candidate j's position (the record's first two 16-byte words: x, and h
// beside it) and, if j is in range, calls the pair body, which takes the
// rest of j's record from record(j) without loading the position again
// (the rates of the 3-D dam break loaded it twice: three 8-byte loads for
// the range check, then the whole record; doc/cuda.md, "Record loads").
// Valid because every walk calls the body for j right after reading x[j].
template<class R>
struct PackedRecordCursor
{
    static constexpr int headWords = 2;
    static_assert(offsetof(PackedParticleOf<R>, h) + sizeof(R) <= 16 * headWords, "x and h in the head");

    const PackedParticleOf<R>* p;
#ifdef __CUDA_ARCH__
    // The head as the words it was loaded in, read back field by field: a
    // head kept as a record written through a cast pointer stayed in local
    // memory (a store a candidate that nothing read).
    mutable double2 head[headWords];
#endif

    SPH_HD PackedPosition<R> operator[](int j) const
    {
#ifdef __CUDA_ARCH__
        const double2* from = reinterpret_cast<const double2*>(p + j);
        for (int k = 0; k < headWords; ++k)
        {
            head[k] = __ldg(from + k);
        }
        if constexpr (std::is_same_v<R, float>)
        {
            // hi.x hi.y | hi.z lo.x | lo.y lo.z: the words' low halves first
            const auto lowHalf = [](double w) { return __int_as_float(__double2loint(w)); };
            const auto highHalf = [](double w) { return __int_as_float(__double2hiint(w)); };
            SplitPosition x;
            x.hi = VectorT<float>(lowHalf(head[0].x), highHalf(head[0].x), lowHalf(head[0].y));
            x.lo = VectorT<float>(highHalf(head[0].y), lowHalf(head[1].x), highHalf(head[1].x));
            return x;
        }
        else
        {
            return Vector(head[0].x, head[0].y, head[1].x);
        }
#else
        return p[j].x;
#endif
    }
    // A new record, not one kept in the cursor: what the cursor keeps from
    // one candidate to the next is live across the loop, and a kept tail
    // went to local memory (ptxas: 80 bytes of stack instead of 24).
    SPH_HD PackedParticleOf<R> record(int j) const
    {
#ifdef __CUDA_ARCH__
        PackedParticleOf<R> r;
        double2* to = reinterpret_cast<double2*>(&r);
        for (int k = 0; k < headWords; ++k)
        {
            to[k] = head[k];
        }
        loadPackedWords(p, j, headWords, packedWords<R>, r);
        return r;
#else
        return p[j];
#endif
    }
};
template<class R>
PackedRecordCursor(const PackedParticleOf<R>*) -> PackedRecordCursor<R>;

struct RateOutputs
{
    Vector* ace = nullptr;     // dv/dt without body forces
    double* arho = nullptr;    // drho/dt
    double* sigma = nullptr;   // max_j |h v_ij . r_ij / (r^2 + eta^2)| (time step)
};

// The wall state the no-slip model extrapolates from the fluid (Adami et al. 2012).
struct WallOutputs
{
    double* p = nullptr;
    double* rho = nullptr;
    Vector* uViscous = nullptr;
};

struct RateCoefficients
{
    Vector bodyAcceleration;  // g + extra body force: the hydrostatic field walls extrapolate with
    double delta = 0;         // density diffusion coefficient
    double hMax = 0;          // largest h: the search radius is support * hMax
    // Fourtakas' hydrostatic series of each phase in both arithmetics:
    // formed once an evaluation, not a pair (in the pair loop they cost two
    // divisions and three conversions from double a pair; held across it,
    // spilled registers).
    HydrostaticDensity<double> hydrostatic[PhaseTable::maxPhases];
    HydrostaticDensity<float> hydrostaticFloat[PhaseTable::maxPhases];

    template<class R>
    SPH_HD const HydrostaticDensity<R>& hydrostaticOf(int phase) const
    {
        if constexpr (std::is_same_v<R, float>)
        {
            return hydrostaticFloat[phase];
        }
        else
        {
            return hydrostatic[phase];
        }
    }
};

// The coefficients of one evaluation of the rates (both backends build them so).
inline RateCoefficients rateCoefficientsOf(const Vector& bodyAcceleration, double delta, double hMax,
                                           const PhaseTable& phases)
{
    RateCoefficients k;
    k.bodyAcceleration = bodyAcceleration;
    k.delta = delta;
    k.hMax = hMax;
    for (int i = 0; i < phases.n; ++i)
    {
        const PhaseConstants& ph = phases[i];
        k.hydrostatic[i] = HydrostaticDensity<double>(ph.rho0, ph.B, ph.gamma);
        k.hydrostaticFloat[i] = HydrostaticDensity<float>(float(ph.rho0), float(ph.B), float(ph.gamma));
    }
    return k;
}

} // namespace sph
