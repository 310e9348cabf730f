// Compares the particle fields of one time in two cases (the same case run
// on the CPU and on the GPU): the largest difference of position (in units
// of the smallest h), velocity (of the largest speed), density and h
// (relative). Exit 1 when one exceeds the tolerance, so that a script or
// CTest can fail on it. Core library only (no GoogleTest): it builds on a
// GPU host without a package registry.
//   sphCompareFields caseA caseB time [tolerance] [-matchPositions]
// -matchPositions: pair each particle of A with the nearest particle of B
// of the same kind and phase instead of the one at the same index (for a
// run whose particles are in another order: the GPU's lists reused over
// steps keep an older cell order); a particle of A with none within h/2,
// or whose nearest was taken, counts as a mismatch.
#include "TimeDirectory.H"
#include "error.H"

#include <algorithm>
#include <array>
#include <map>
#include <vector>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace sph;

namespace
{

// For each particle of a, the index of its partner in b: the nearest
// particle of the same kind and phase within half the smallest h (cells of
// that size, the 27 around a's), -1 where there is none or it was taken.
std::vector<long> matchByPosition(const ParticleFields& a, const ParticleFields& b, double hMin)
{
    const double cell = 0.5 * hMin;
    auto key = [&](const Vector& x) {
        return std::array<long, 3>{static_cast<long>(std::floor(x.x / cell)), static_cast<long>(std::floor(x.y / cell)),
                                   static_cast<long>(std::floor(x.z / cell))};
    };
    std::map<std::array<long, 3>, std::vector<std::size_t>> cells;
    for (std::size_t j = 0; j < b.size(); ++j)
    {
        cells[key(b.position[j])].push_back(j);
    }
    std::vector<long> partner(a.size(), -1);
    std::vector<bool> taken(b.size(), false);
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        const std::array<long, 3> c = key(a.position[i]);
        double best = cell * cell;
        long found = -1;
        for (long dz = -1; dz <= 1; ++dz)
            for (long dy = -1; dy <= 1; ++dy)
                for (long dx = -1; dx <= 1; ++dx)
                {
                    const auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
                    if (it == cells.end()) continue;
                    for (const std::size_t j : it->second)
                    {
                        const double d2 = magSqr(a.position[i] - b.position[j]);
                        if (a.kind[i] == b.kind[j] && a.phase[i] == b.phase[j] && d2 < best)
                        {
                            best = d2;
                            found = static_cast<long>(j);
                        }
                    }
                }
        if (found >= 0 && !taken[static_cast<std::size_t>(found)])
        {
            taken[static_cast<std::size_t>(found)] = true;
            partner[i] = found;
        }
    }
    return partner;
}

} // namespace

int main(int argc, char** argv)
{
    std::vector<std::string> args;
    bool matchPositions = false;
    for (int k = 1; k < argc; ++k)
    {
        const std::string arg = argv[k];
        if (arg == "-matchPositions")
        {
            matchPositions = true;
        }
        else
        {
            args.push_back(arg);
        }
    }
    if (args.size() < 3 || args.size() > 4)
    {
        std::fprintf(stderr,
                     "Usage: sphCompareFields caseA caseB time [tolerance (default 1e-9)] [-matchPositions]\n");
        return 2;
    }
    const double tolerance = args.size() > 3 ? std::atof(args[3].c_str()) : 1e-9;
    try
    {
        const ParticleFields a = readTimeDirectory(args[0], args[2]);
        const ParticleFields b = readTimeDirectory(args[1], args[2]);
        if (a.size() != b.size())
        {
            std::fprintf(stderr, "different particle counts: %zu and %zu\n", a.size(), b.size());
            return 1;
        }
        double hMin = 1e300, uMax = 0;
        for (std::size_t i = 0; i < a.size(); ++i)
        {
            hMin = std::min(hMin, a.h[i]);
            uMax = std::max(uMax, mag(a.U[i]));
        }
        uMax = std::max(uMax, 1e-12);
        double dx = 0, du = 0, drho = 0, dh = 0;
        int mismatched = 0;
        std::vector<long> partner;
        if (matchPositions)
        {
            partner = matchByPosition(a, b, hMin);
        }
        for (std::size_t i = 0; i < a.size(); ++i)
        {
            const long pj = matchPositions ? partner[i] : static_cast<long>(i);
            if (pj < 0)
            {
                ++mismatched;
                continue;
            }
            const std::size_t j = static_cast<std::size_t>(pj);
            if (a.kind[i] != b.kind[j] || a.phase[i] != b.phase[j])
            {
                ++mismatched;
                continue;
            }
            dx = std::max(dx, mag(a.position[i] - b.position[j]) / hMin);
            du = std::max(du, mag(a.U[i] - b.U[j]) / uMax);
            drho = std::max(drho, std::abs(a.rho[i] - b.rho[j]) / a.rho[i]);
            dh = std::max(dh, std::abs(a.h[i] - b.h[j]) / a.h[i]);
        }
        const double worst = std::max(std::max(dx, du), std::max(drho, dh));
        std::printf("particles %zu  max |dx|/h %.3g  max |du|/|u|max %.3g  max |drho|/rho %.3g  max |dh|/h %.3g"
                    "  order mismatches %d  (tolerance %.3g)\n",
                    a.size(), dx, du, drho, dh, mismatched, tolerance);
        return (mismatched == 0 && worst <= tolerance) ? 0 : 1;
    }
    catch (const FatalError& e)
    {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
}
