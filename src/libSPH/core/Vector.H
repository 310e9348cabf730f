#pragma once
// A three-component vector of scalars. 2-D cases keep z = 0, as OpenFOAM does.
#include "hostDevice.H"
#include <cmath>

namespace sph
{

template<class Scalar>
struct VectorT
{
    Scalar x, y, z;

    SPH_HD constexpr VectorT() : x(0), y(0), z(0) {}
    SPH_HD constexpr VectorT(Scalar a, Scalar b, Scalar c) : x(a), y(b), z(c) {}

    SPH_HD constexpr Scalar operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    SPH_HD Scalar& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }

    SPH_HD VectorT& operator+=(const VectorT& b) { x += b.x; y += b.y; z += b.z; return *this; }
    SPH_HD VectorT& operator-=(const VectorT& b) { x -= b.x; y -= b.y; z -= b.z; return *this; }
    SPH_HD VectorT& operator*=(Scalar s) { x *= s; y *= s; z *= s; return *this; }
};

template<class S> SPH_HD constexpr VectorT<S> operator+(const VectorT<S>& a, const VectorT<S>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template<class S> SPH_HD constexpr VectorT<S> operator-(const VectorT<S>& a, const VectorT<S>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template<class S> SPH_HD constexpr VectorT<S> operator-(const VectorT<S>& a) { return {-a.x, -a.y, -a.z}; }
template<class S> SPH_HD constexpr VectorT<S> operator*(S s, const VectorT<S>& a) { return {s * a.x, s * a.y, s * a.z}; }
template<class S> SPH_HD constexpr VectorT<S> operator*(const VectorT<S>& a, S s) { return {s * a.x, s * a.y, s * a.z}; }
template<class S> SPH_HD constexpr VectorT<S> operator/(const VectorT<S>& a, S s) { return {a.x / s, a.y / s, a.z / s}; }
template<class S> SPH_HD constexpr S dot(const VectorT<S>& a, const VectorT<S>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template<class S> SPH_HD constexpr VectorT<S> cross(const VectorT<S>& a, const VectorT<S>& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
template<class S> SPH_HD constexpr S magSqr(const VectorT<S>& a) { return dot(a, a); }
template<class S> SPH_HD inline S mag(const VectorT<S>& a) { return std::sqrt(magSqr(a)); }
template<class S> SPH_HD constexpr bool operator==(const VectorT<S>& a, const VectorT<S>& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
template<class S> SPH_HD constexpr bool operator!=(const VectorT<S>& a, const VectorT<S>& b) { return !(a == b); }

using Vector = VectorT<double>;

// The same vector in another scalar type (the pair arithmetic's precision).
template<class T, class S>
SPH_HD constexpr VectorT<T> vectorCast(const VectorT<S>& v)
{
    return {static_cast<T>(v.x), static_cast<T>(v.y), static_cast<T>(v.z)};
}

// A parameter that does not take part in template argument deduction: the
// pair terms take their scalar type from their vectors (or double), so
// that plain numbers convert.
template<class T>
struct TypeIdentity
{
    using type = T;
};
template<class T>
using NoDeduce = typename TypeIdentity<T>::type;

} // namespace sph
