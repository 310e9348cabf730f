#pragma once
// A position as two floats a component, x = hi + lo with hi the float
// nearest x and lo = float(x - hi): the 24 bytes of a double Vector and 48
// of its 53 bits, but the separation of two neighbours comes out of float
// arithmetic alone. The float records of the rates keep their positions
// so (ParticleRates.H): r_ij in double and its conversion to float cost a
// 3-D pair about 30 instructions on the GPU (doc/performance.md, "Where a
// pair's instructions go").
//
// Accuracy of separation(a, b) = (a.hi - b.hi) + (a.lo - b.lo): for
// neighbours of one sign within a factor 2 the difference of the his is
// exact (Sterbenz), otherwise rounded to half a unit of the last place of
// a result no larger than r_ij; the los are 2^-24 of the positions. So r_ij
// is within one unit of its last place of the exact separation (the double
// difference rounded to float: within half of one), relative to r_ij and
// not to the positions: the float pair terms see r_ij as accurate as
// before, and no position loses its accuracy.
#include "Vector.H"

namespace sph
{

// The double nearest v with a float's 24 significant bits (Veltkamp's
// split, 2^29 + 1 = 536870913), so that v - high is exact. Not as
// double(float(v)): GCC 12's SLP vectoriser folds that round trip into v
// for the y and z of three in a row (-O2 and -O3; lo came out zero, as
// NeighbourList.splitPositionsWalkAsDouble* found). The product is kept
// out of a fused multiply-add on the GPU (one would break the split).
SPH_HD inline double high24(double v)
{
#ifdef __CUDA_ARCH__
    const double c = __dmul_rn(536870913.0, v);
#else
    const double c = 536870913.0 * v;
#endif
    return c - (c - v);
}

struct SplitPosition
{
    VectorT<float> hi, lo;

    SplitPosition() = default;
    SPH_HD explicit SplitPosition(const Vector& x)
    {
        const Vector h(high24(x.x), high24(x.y), high24(x.z));
        hi = vectorCast<float>(h);     // exact: h has 24 bits
        lo = vectorCast<float>(x - h);  // x - h exact in double, rounded to float
    }

    SPH_HD Vector value() const
    {
        return Vector(double(hi.x) + double(lo.x), double(hi.y) + double(lo.y), double(hi.z) + double(lo.z));
    }
};

// a - b in float, for positions closer than half any coordinate's magnitude
// or straddling zero (neighbours; a periodic image needs the double path).
SPH_HD inline VectorT<float> separation(const SplitPosition& a, const SplitPosition& b)
{
    return (a.hi - b.hi) + (a.lo - b.lo);
}

// The double position of either kind (the cell walk and the image offsets
// work in double).
SPH_HD inline Vector positionValue(const Vector& x) { return x; }
SPH_HD inline Vector positionValue(const SplitPosition& x) { return x.value(); }

} // namespace sph
