// Compares the particle fields of one time in two cases (the same case run
// on the CPU and on the GPU): the largest difference of position (in units
// of the smallest h), velocity (of the largest speed), density and h
// (relative). Exit 1 when one exceeds the tolerance, so that a script or
// CTest can fail on it. Core library only (no GoogleTest): it builds on a
// GPU host without a package registry.
//   sphCompareFields caseA caseB time [tolerance]
#include "TimeDirectory.H"
#include "error.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace sph;

int main(int argc, char** argv)
{
    if (argc < 4)
    {
        std::fprintf(stderr, "Usage: sphCompareFields caseA caseB time [tolerance (default 1e-9)]\n");
        return 2;
    }
    const double tolerance = argc > 4 ? std::atof(argv[4]) : 1e-9;
    try
    {
        const ParticleFields a = readTimeDirectory(argv[1], argv[3]);
        const ParticleFields b = readTimeDirectory(argv[2], argv[3]);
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
        for (std::size_t i = 0; i < a.size(); ++i)
        {
            if (a.kind[i] != b.kind[i] || a.phase[i] != b.phase[i])
            {
                ++mismatched;
                continue;
            }
            dx = std::max(dx, mag(a.position[i] - b.position[i]) / hMin);
            du = std::max(du, mag(a.U[i] - b.U[i]) / uMax);
            drho = std::max(drho, std::abs(a.rho[i] - b.rho[i]) / a.rho[i]);
            dh = std::max(dh, std::abs(a.h[i] - b.h[i]) / a.h[i]);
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
