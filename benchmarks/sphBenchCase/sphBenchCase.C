// sphBenchCase: the particles of a benchmark case of any size, written into
// a case whose dictionaries are already there (benchmarks/gpuBenchmarks
// copies them), so that million-particle cases are made on the GPU host
// itself: it needs only the core library (sphParticles needs muparser).
//   sphBenchCase rayleighTaylor CASE N   2-D, 1 m x 2 m, about N particles
//   sphBenchCase damBreak CASE N         3-D, SPHERIC benchmark 2 tank
// Geometry as the tutorials and the issue give them; densities from the
// hydrostatic pressure through the case's own equation of state
// (constant/phaseProperties), walls of dynamic boundary particles.
#include "Dictionary.H"
#include "ParticleFields.H"
#include "ParticleKind.H"
#include "PhaseProperties.H"
#include "TaitEquationOfState.H"
#include "TimeDirectory.H"
#include "argList.H"
#include "error.H"
#include "fileOps.H"
#include "numberFormat.H"

#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <unistd.h>

using namespace sph;

namespace
{

struct Builder
{
    ParticleFields f;
    const PhaseProperties& phases;
    int dims;
    double dp, h;

    double density(int phase, double p) const
    {
        const Phase& ph = phases[static_cast<std::size_t>(phase)];
        return TaitEquationOfState(ph.rho0, ph.gamma, ph.B).density(p);
    }

    void add(const Vector& x, int phase, ParticleKind kind, double p)
    {
        const double rho0 = phases[static_cast<std::size_t>(phase)].rho0;
        const double volume = dims == 3 ? dp * dp * dp : dp * dp;
        f.append(x, Vector(), kind == ParticleKind::fluid ? density(phase, p) : rho0, p, rho0 * volume, h, phase,
                 static_cast<int>(kind));
    }
};

void writeDomain(const std::string& caseDir, int dims, double dp, double h, const Vector& lo, const Vector& hi,
                 std::size_t n)
{
    const std::string path = caseDir + "/constant/domain";
    std::ofstream os(path + ".tmp");
    os << "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object domain;\n}\n"
       << "// Written by sphBenchCase\n"
       << "dimensions " << dims << ";\ndp " << formatScalar(dp) << ";\nh0 " << formatScalar(h) << ";\n"
       << "min (" << formatScalar(lo.x) << ' ' << formatScalar(lo.y) << ' ' << formatScalar(lo.z) << ");\n"
       << "max (" << formatScalar(hi.x) << ' ' << formatScalar(hi.y) << ' ' << formatScalar(hi.z) << ");\n"
       << "periodic ();\nnParticles " << n << ";\n";
    os.close();
    if (!os || std::rename((path + ".tmp").c_str(), path.c_str()) != 0)
    {
        throw FatalError("Cannot write " + path);
    }
}

// 2-D Rayleigh-Taylor (Table 5): heavy over light, interface
// y = 1 - 0.15 sin(2 pi x), three wall layers, g = 1.
void rayleighTaylor(Builder& b, double target)
{
    const double L = 1, H = 2, g = 1, A = 0.15;
    const int layers = 3;
    const int light = b.phases.index("light"), heavy = b.phases.index("heavy");
    if (light < 0 || heavy < 0)
    {
        throw FatalError("rayleighTaylor needs phases light and heavy in constant/phaseProperties");
    }
    // (L/dp + 2 layers)(H/dp + 2 layers) = target
    b.dp = std::sqrt(L * H / target);
    const int nx = static_cast<int>(std::lround(L / b.dp)), ny = 2 * nx;
    b.dp = L / nx;
    b.h = 1.3 * b.dp;
    const double rhoL = b.phases[static_cast<std::size_t>(light)].rho0, rhoH = b.phases[static_cast<std::size_t>(heavy)].rho0;
    for (int j = -layers; j < ny + layers; ++j)
    {
        for (int i = -layers; i < nx + layers; ++i)
        {
            const Vector x((i + 0.5) * b.dp, (j + 0.5) * b.dp, 0);
            if (i < 0 || j < 0 || i >= nx || j >= ny)
            {
                b.add(x, light, ParticleKind::wall, 0);
                continue;
            }
            const double yi = 1 - A * std::sin(2 * M_PI * x.x);
            const bool isHeavy = x.y > yi;
            const double p = isHeavy ? rhoH * g * (H - x.y) : rhoH * g * (H - yi) + rhoL * g * (yi - x.y);
            b.add(x, isHeavy ? heavy : light, ParticleKind::fluid, p);
        }
    }
    writeDomain(".", 2, b.dp, b.h, Vector(0, 0, 0), Vector(L, H, 0), b.f.size());
}

// 3-D dam break, SPHERIC benchmark 2 (Kleefsman et al. 2005): tank
// 3.22 x 1 x 1 m (open top), water column 1.228 x 1 x 0.55 m at the far end,
// box obstacle 0.161 x 0.403 x 0.161 m; h = 2 dp (the h/dp), walls
// as thick as the kernel support.
void damBreak(Builder& b, double target)
{
    const double Lx = 3.22, Ly = 1, Lz = 1, wx = 1.228, wz = 0.55, g = 9.81;
    const int water = 0;
    // fluid 0.675 m^3 and about 11.7 m^2 of 4-layer walls: solve for dp
    const double fluidVolume = wx * Ly * wz, wallArea = Lx * Ly + 2 * Lx * Lz + 2 * Ly * Lz;
    double dp = std::cbrt(fluidVolume / target);
    for (int it = 0; it < 50; ++it)
    {
        dp = std::cbrt((fluidVolume + 4 * dp * wallArea) / target);
    }
    const int layers = 4;
    const int nx = static_cast<int>(std::lround(Lx / dp)), ny = static_cast<int>(std::lround(Ly / dp)),
              nz = static_cast<int>(std::lround(Lz / dp));
    const double dx = Lx / nx, dy = Ly / ny, dz = Lz / nz;
    b.dp = std::cbrt(dx * dy * dz);
    b.h = 2 * b.dp;
    const double rho0 = b.phases[water].rho0;
    auto inObstacle = [](const Vector& x) {
        return x.x > 0.6635 && x.x < 0.8245 && x.y > 0.2985 && x.y < 0.7015 && x.z < 0.161;
    };
    for (int k = -layers; k < nz; ++k)
    {
        for (int j = -layers; j < ny + layers; ++j)
        {
            for (int i = -layers; i < nx + layers; ++i)
            {
                const Vector x((i + 0.5) * dx, (j + 0.5) * dy, (k + 0.5) * dz);
                if (i < 0 || j < 0 || k < 0 || i >= nx || j >= ny)
                {
                    b.add(x, water, ParticleKind::wall, 0);
                }
                else if (inObstacle(x))
                {
                    b.add(x, water, ParticleKind::wall, 0);
                }
                else if (x.x > Lx - wx && x.z < wz)
                {
                    b.add(x, water, ParticleKind::fluid, rho0 * g * (wz - x.z));
                }
            }
        }
    }
    writeDomain(".", 3, b.dp, b.h, Vector(0, 0, 0), Vector(Lx, Ly, Lz), b.f.size());
}

} // namespace

int main(int argc, char** argv)
{
    ArgList args("sphBenchCase", "Write the particles (0/, constant/domain) of a benchmark case of about N particles.");
    args.addOption("geometry", "rayleighTaylor|damBreak", "The case");
    args.addOption("particles", "N", "About how many particles");
    return runApplication(args, argc, argv, [](ArgList& args) {
        const std::string geometry = args.option("geometry");
        const double target = args.optionScalar("particles");
        if (!(target >= 100))
        {
            throw FatalError("-particles must be at least 100");
        }
        const PhaseProperties phases = PhaseProperties::read(args.caseDir());
        Builder b{ParticleFields(), phases, geometry == "damBreak" ? 3 : 2, 0, 0};
        b.f.phaseNames = phases.names();
        if (chdir(args.caseDir().c_str()) != 0)
        {
            throw FatalError("Cannot enter " + args.caseDir());
        }
        if (geometry == "rayleighTaylor")
        {
            rayleighTaylor(b, target);
        }
        else if (geometry == "damBreak")
        {
            damBreak(b, target);
        }
        else
        {
            throw FatalError("Unknown -geometry '" + geometry + "'; valid: rayleighTaylor damBreak");
        }
        writeTimeDirectory(".", "0", b.f, TimeState{}, FieldFormat{WriteFormat::binary, 0});
        std::cout << geometry << ": " << b.f.size() << " particles, dp " << b.dp << ", h " << b.h << '\n';
        return 0;
    });
}
