#pragma once
// Physical dimensions as OpenFOAM writes them: exponents of
// [mass length time temperature moles current luminous-intensity].
#include <array>
#include <string>

namespace sph
{

class DimensionSet
{
public:
    enum { mass, length, time, temperature, moles, current, luminous, nDimensions };

    constexpr DimensionSet() : exponents_{} {}
    constexpr DimensionSet(double M, double L, double T, double Th = 0, double N = 0,
                           double I = 0, double J = 0)
        : exponents_{M, L, T, Th, N, I, J}
    {
    }

    double operator[](int i) const { return exponents_[i]; }
    double& operator[](int i) { return exponents_[i]; }

    bool operator==(const DimensionSet& b) const;
    bool operator!=(const DimensionSet& b) const { return !(*this == b); }

    // "[0 2 -1 0 0 0 0]"
    std::string str() const;

    // Parses the inside of [...]: 5 or 7 exponents ("0 2 -1 0 0"), or units
    // such as "m^2/s", "kg/m^3", "m s^-2". Throws std::invalid_argument with
    // the reason on malformed text.
    static DimensionSet parse(const std::string& inside);

private:
    std::array<double, nDimensions> exponents_;
};

namespace dimensions
{
inline constexpr DimensionSet none{0, 0, 0};
inline constexpr DimensionSet length{0, 1, 0};
inline constexpr DimensionSet time{0, 0, 1};
inline constexpr DimensionSet velocity{0, 1, -1};
inline constexpr DimensionSet acceleration{0, 1, -2};
inline constexpr DimensionSet density{1, -3, 0};
inline constexpr DimensionSet pressure{1, -1, -2};
inline constexpr DimensionSet kinematicViscosity{0, 2, -1};
inline constexpr DimensionSet dynamicViscosity{1, -1, -1};
inline constexpr DimensionSet surfaceTension{1, 0, -2};
} // namespace dimensions

} // namespace sph
