// The Shepard interpolation along lines: exact for constants, exact for
// linear fields at the symmetry points of a lattice and within a derived
// bound elsewhere, fluid only, periodic images, and the raw files.
#include "LineSampler.H"
#include "SetsFunctionObject.H"
#include "numberFormat.H"
#include "samplingTestCase.H"

#include <sstream>

using namespace sph;
using namespace sphTest;

namespace
{

const double dp = 0.1;

LineSampler sampler(const std::string& fields, const std::string& sets, std::ostream* log = nullptr)
{
    LineSampler s(Dictionary::parse("fields " + fields + ";\nsets " + sets + ";\n", "sampleDict"));
    if (log)
    {
        s.setLog(*log);
    }
    return s;
}

std::string line(const std::string& name, const std::string& axis, const Vector& a, const Vector& b, int n)
{
    auto v = [](const Vector& x) {
        return "(" + formatScalar(x.x) + " " + formatScalar(x.y) + " " + formatScalar(x.z) + ")";
    };
    return name + " { type uniform; axis " + axis + "; start " + v(a) + "; end " + v(b) + "; nPoints "
         + std::to_string(n) + "; }";
}

double relErr(double a, double b, double scale) { return std::abs(a - b) / scale; }

} // namespace

// Shepard divides by the kernel sum, so a constant comes back to round-off
// everywhere a fluid particle reaches, also where the support is cut by the
// free surface (the line runs out of the lattice on both sides).
TEST(LineSampler, ConstantsAreExact)
{
    ParticleFields f;
    f.extraScalars["alpha"];
    addLattice(f, 20, 20, dp, Vector(), fluid, [](const Vector&, Vector& U, double& rho, double& p, int&) {
        U = Vector(1.5, -2.25, 0);
        rho = 998.2;
        p = 123.4;
    });
    for (auto& a : f.extraScalars["alpha"]) a = 0.3;
    std::ostringstream log;
    LineSampler s = sampler("(U p rho alpha phase h mass)", "(" + line("l", "xyz", Vector(-0.4, 0.13, 0), Vector(2.4, 1.77, 0), 37) + ")", &log);
    const auto r = s.sample(makeState(f));
    ASSERT_EQ(r.size(), 1u);
    EXPECT_GT(r[0].points.size(), 25u);
    EXPECT_LT(r[0].points.size(), 37u);  // the ends lie beyond every support
    EXPECT_EQ(r[0].scalarNames, (std::vector<std::string>{"p", "rho", "alpha", "phase", "h", "mass"}));
    const std::vector<double> expected{123.4, 998.2, 0.3, 0.0, 1.3 * dp, 998.2 * dp * dp};
    for (std::size_t k = 0; k < r[0].points.size(); ++k)
    {
        for (std::size_t q = 0; q < expected.size(); ++q)
        {
            EXPECT_LE(std::abs(r[0].scalars[q][k] - expected[q]), 1e-12 * std::abs(expected[q]))
                << r[0].scalarNames[q] << " at point " << r[0].points[k];
        }
        const Vector U = r[0].vectors[0][k];
        EXPECT_LE(std::abs(U.x - 1.5), 1e-12 * 1.5);
        EXPECT_LE(std::abs(U.y + 2.25), 1e-12 * 2.25);
        EXPECT_EQ(U.z, 0.0);
    }
    EXPECT_NE(log.str().find("FOAM Warning"), std::string::npos) << log.str();
}

// A linear field u_x = a + b y. The Shepard sum is linear in the particle
// values, so it returns a + b ybar, ybar = sum y_j W_j V_j / sum W_j V_j:
// the error is b (ybar - y). At a centre of symmetry of the lattice (a
// particle, a midpoint between two, a cell centre) with the support inside
// the lattice, mirrored particles have equal weights and ybar = y exactly;
// what remains is round-off of sums of about 50 terms: 1e-12 of the values
// is a wide margin.
TEST(LineSampler, LinearFieldIsExactAtLatticeSymmetryPoints)
{
    const double a = 2.5, b = -1.75;
    ParticleFields f;
    addLattice(f, 20, 30, dp, Vector(), fluid,
               [&](const Vector& x, Vector& U, double&, double& p, int&) { U = Vector(a + b * x.y, 0, 0); p = a + b * x.y; });
    // x = 1 lies midway between two columns; y steps by dp/2, alternately on
    // a row and midway between two; the supports (2.6 dp) stay inside.
    LineSampler s = sampler("(U p)", "(" + line("l", "y", Vector(1, 1, 0), Vector(1, 2, 0), 21) + ")");
    const auto r = s.sample(makeState(f));
    ASSERT_EQ(r[0].points.size(), 21u);
    const double scale = std::abs(a) + std::abs(b) * 3;
    for (std::size_t k = 0; k < 21; ++k)
    {
        const double y = s.sets()[0].points()[k].y;
        EXPECT_LE(relErr(r[0].vectors[0][k].x, a + b * y, scale), 1e-12) << "y = " << y;
        EXPECT_LE(relErr(r[0].scalars[0][k], a + b * y, scale), 1e-12) << "y = " << y;
        EXPECT_LE(std::abs(r[0].vectors[0][k].y), 1e-300);
    }
}

// Elsewhere ybar - y is a periodic function of the point's offset in the
// lattice cell, zero at the symmetry points. For the Wendland C2 kernel at
// h = 1.3 dp its largest value over the cell is 0.0055 dp (computed on a
// 21 x 21 grid of offsets: the first Fourier mode of the lattice seen
// through a kernel four spacings wide), so |error| <= 0.01 |b| dp bounds
// it. The sampled value must also equal a + b ybar with ybar summed here by
// brute force, which pins the interpolation down to round-off.
TEST(LineSampler, LinearFieldAnywhereWithinTheDerivedBound)
{
    const double a = 2.5, b = -1.75;
    ParticleFields f;
    addLattice(f, 24, 30, dp, Vector(), fluid, [&](const Vector& x, Vector& U, double&, double&, int&) { U = Vector(a + b * x.y, 0, 0); });
    LineSampler s = sampler("(U)", "(" + line("l", "distance", Vector(0.83, 0.77, 0), Vector(1.21, 2.13, 0), 17) + ")");
    const auto r = s.sample(makeState(f));
    ASSERT_EQ(r[0].points.size(), 17u);
    const double scale = std::abs(a) + std::abs(b) * 3;
    double largest = 0;
    for (std::size_t k = 0; k < 17; ++k)
    {
        const Vector x = s.sets()[0].points()[k];
        const double ybar = bruteShepard(f, x, [&](std::size_t j) { return f.position[j].y; });
        const double u = r[0].vectors[0][k].x;
        EXPECT_LE(relErr(u, a + b * ybar, scale), 1e-12) << "at y = " << x.y;
        EXPECT_LE(std::abs(u - (a + b * x.y)), 0.01 * std::abs(b) * dp) << "at y = " << x.y;
        largest = std::max(largest, std::abs(ybar - x.y));
    }
    EXPECT_GT(largest, 1e-6 * dp);  // the points are not all symmetric: the bound is tested
}

// Wall particles with absurd values right below the fluid: none of them may
// leak into the samples, and a point that only wall particles reach is left
// out (with one warning for the set, however often it is sampled).
TEST(LineSampler, WallParticlesAreLeftOut)
{
    ParticleFields f;
    addLattice(f, 20, 10, dp, Vector(), fluid, [](const Vector&, Vector& U, double& rho, double& p, int&) {
        U = Vector(1, 0, 0);
        rho = 1000;
        p = 5;
    });
    addLattice(f, 26, 3, dp, Vector(-0.3, -0.3, 0), wall, [](const Vector&, Vector& U, double& rho, double& p, int& ph) {
        U = Vector(1e6, 1e6, 0);
        rho = 1e-3;
        p = 1e9;
        ph = 1;
    });
    std::ostringstream log;
    LineSampler s = sampler("(U p phase)", "(" + line("near", "x", Vector(0.1, 0.02, 0), Vector(1.9, 0.02, 0), 10) + " "
                                               + line("inWall", "y", Vector(1, -0.25, 0), Vector(1, -0.28, 0), 2) + ")",
                            &log);
    for (int pass = 0; pass < 2; ++pass)
    {
        const auto r = s.sample(makeState(f));
        ASSERT_EQ(r[0].points.size(), 10u);
        for (std::size_t k = 0; k < 10; ++k)
        {
            EXPECT_LE(std::abs(r[0].vectors[0][k].x - 1), 1e-12);
            EXPECT_LE(std::abs(r[0].vectors[0][k].y), 1e-12);
            EXPECT_LE(std::abs(r[0].scalars[0][k] - 5), 5e-12);
            EXPECT_EQ(r[0].scalars[1][k], 0.0);
        }
        EXPECT_TRUE(r[1].points.empty());
    }
    const std::string w = log.str();
    EXPECT_NE(w.find("set 'inWall': 2 of 2 points"), std::string::npos) << w;
    EXPECT_EQ(w.find("FOAM Warning"), w.rfind("FOAM Warning")) << "warned more than once:\n" << w;
}

// No-slip walls: the velocity next to a wall is the field the wall model
// defines, with wall particles mirrored about the wall speed. A shear flow
// u = g y over a wall at y = 0 moving at 0 then reads 0 on the wall (to the
// lattice's error) where the fluid-only average reads the first layers' mean;
// scalars stay fluid-only.
TEST(LineSampler, NoSlipWallsAreSampledWithTheirMirroredVelocity)
{
    const double g = 2.0;
    ParticleFields f;
    addLattice(f, 20, 10, dp, Vector(), fluid, [&](const Vector& x, Vector& U, double&, double& p, int&) {
        U = Vector(g * x.y, 0, 0);
        p = 5;
    });
    addLattice(f, 20, 3, dp, Vector(0, -0.3, 0), wall, [](const Vector&, Vector& U, double&, double& p, int&) {
        U = Vector();
        p = 1e9;
    });
    LineSampler s = sampler("(U p)", "(" + line("wall", "y", Vector(1, 0, 0), Vector(1, 0.3, 0), 4) + ")");
    RunState state = makeState(f);
    const auto fluidOnly = s.sample(state);
    state.noSlipWalls = true;
    const auto mirrored = s.sample(state);
    ASSERT_EQ(mirrored[0].points.size(), 4u);
    // On the wall: the mirrored field passes close to the wall speed (the
    // mirror is the fluid average over the support, first order: measured
    // 0.047 g dp here)...
    EXPECT_LT(std::abs(mirrored[0].vectors[0][0].x), 0.1 * g * dp);
    // ...the fluid-only average does not (about the first layers' speed).
    EXPECT_GT(fluidOnly[0].vectors[0][0].x, 0.3 * g * dp);
    // Away from the wall (y >= 2h) both are the linear field.
    for (std::size_t k = 3; k < 4; ++k)
    {
        EXPECT_NEAR(mirrored[0].vectors[0][k].x, g * 0.3, 1e-9);
        EXPECT_NEAR(fluidOnly[0].vectors[0][k].x, g * 0.3, 1e-9);
    }
    for (std::size_t k = 0; k < 4; ++k)
    {
        EXPECT_NEAR(mirrored[0].scalars[0][k], 5, 5e-12);  // p never sees the walls
    }
}

// Periodic in x over [0, 1): a point near x = 1 sees the particles near
// x = 0, and a point beyond the period is its image inside.
TEST(LineSampler, PeriodicDirectionsWrap)
{
    ParticleFields f;
    addLattice(f, 10, 10, dp, Vector(), fluid, [](const Vector& x, Vector& U, double&, double& p, int&) {
        p = x.x < 0.3 ? 1 : 0;
        U = Vector(x.x, 0, 0);
    });
    PeriodicBox box;
    box.periodic[0] = true;
    box.min = Vector(0, 0, 0);
    box.max = Vector(1, 1, 0);
    const std::string sets = "(" + line("edge", "x", Vector(0.97, 0.5, 0), Vector(1.02, 0.5, 0), 2) + " "
                           + line("inside", "x", Vector(-0.03, 0.5, 0), Vector(0.02, 0.5, 0), 2) + ")";
    LineSampler s = sampler("(p U)", sets);
    const auto open = s.sample(makeState(f));
    const auto wrapped = s.sample(makeState(f, box));
    // Without the period nothing near x = 0 is seen from x = 0.97.
    EXPECT_EQ(open[0].scalars[0][0], 0.0);
    ASSERT_EQ(wrapped[0].points.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k)
    {
        const Vector x = s.sets()[0].points()[k];
        const double expected = bruteShepard(f, x, [&](std::size_t j) { return f.p[j]; }, box);
        EXPECT_GT(wrapped[0].scalars[0][k], 0.05);
        EXPECT_NEAR(wrapped[0].scalars[0][k], expected, 1e-13);
        // 1.02 is the image of 0.02, 0.97 that of -0.03.
        EXPECT_NEAR(wrapped[0].scalars[0][k], wrapped[1].scalars[0][k], 1e-13);
        EXPECT_NEAR(wrapped[0].vectors[0][k].x, wrapped[1].vectors[0][k].x, 1e-13);
    }
}

// A period shorter than two supports: a point sees two images of some
// particles, which the image search must all add (a cell list refuses it).
TEST(LineSampler, ShortPeriodAddsEveryImage)
{
    ParticleFields f;
    addLattice(f, 4, 10, dp, Vector(), fluid, [](const Vector& x, Vector&, double&, double& p, int&) { p = x.x; });
    PeriodicBox box;
    box.periodic[0] = true;
    box.min = Vector(0, 0, 0);
    box.max = Vector(0.4, 1, 0);
    LineSampler s = sampler("(p)", "(" + line("l", "x", Vector(-0.3, 0.45, 0), Vector(0.7, 0.5, 0), 23) + ")");
    const auto r = s.sample(makeState(f, box));
    ASSERT_EQ(r[0].points.size(), 23u);
    for (std::size_t k = 0; k < 23; ++k)
    {
        const Vector x = s.sets()[0].points()[k];
        EXPECT_NEAR(r[0].scalars[0][k], bruteShepard(f, x, [&](std::size_t j) { return f.p[j]; }, box), 1e-13)
            << "x = " << x.x;
    }
}

// Two phases, index 0 below y = 1 and 1 above: the Shepard average of the
// index is the volume fraction of phase 1, one half on the interface (by
// symmetry) and 0 or 1 a support away from it.
TEST(LineSampler, PhaseIndexAveragesToAVolumeFraction)
{
    ParticleFields f;
    addLattice(f, 20, 20, dp, Vector(), fluid, [](const Vector& x, Vector&, double& rho, double&, int& ph) {
        ph = x.y > 1 ? 1 : 0;
        rho = ph ? 1 : 1000;  // V = m/rho = dp^2 in both phases
    });
    LineSampler s = sampler("(phase)", "(" + line("l", "y", Vector(1, 0.5, 0), Vector(1, 1.5, 0), 21) + ")");
    const auto r = s.sample(makeState(f));
    const auto& alpha = r[0].scalars[0];
    ASSERT_EQ(alpha.size(), 21u);
    EXPECT_EQ(alpha.front(), 0.0);
    EXPECT_NEAR(alpha.back(), 1.0, 1e-12);
    EXPECT_NEAR(alpha[10], 0.5, 1e-12);
    for (std::size_t k = 1; k < 21; ++k)
    {
        EXPECT_GE(alpha[k], alpha[k - 1] - 1e-15);
    }
}

// The files: names, raw layout (coordinates, then the values; no header),
// shortest exact text that reads back to the very numbers, and no
// temporary directory left behind.
TEST(LineSampler, RawFilesReadBackExactly)
{
    TempDir dir;
    ParticleFields f;
    f.extraScalars["alpha"];
    f.extraVectors["vorticity"];
    addLattice(f, 20, 20, dp, Vector(), fluid, [](const Vector& x, Vector& U, double& rho, double& p, int&) {
        U = Vector(std::sin(3 * x.y), x.x * x.y, 0);
        p = 1000 * 9.81 * (2 - x.y);
        rho = 1000 + x.y / 3;
    });
    for (std::size_t j = 0; j < f.size(); ++j)
    {
        f.extraScalars["alpha"][j] = f.position[j].x / 7;
        f.extraVectors["vorticity"][j] = Vector(0, 0, f.position[j].y);
    }
    const Dictionary d = Dictionary::parse(
        "type sets; writeControl timeStep; writeInterval 1; fields (p U rho vorticity alpha);\n"
        "sets { centre { type uniform; axis xyz; start (1 0.4 0); end (1 1.6 0); nPoints 9; }\n"
        "       across { type uniform; axis distance; start (0.3 1 0); end (1.7 1 0); nPoints 5; } }\n",
        "controlDict");
    SetsFunctionObject fo("profiles", d);
    const RunState state = makeState(f, PeriodicBox(), 3, true, dir.str(), "0.25");
    fo.execute(state);

    const fs::path out = dir.path() / "postProcessing" / "profiles" / "0.25";
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(out))
    {
        names.insert(e.path().filename().string());
    }
    EXPECT_EQ(names, (std::set<std::string>{"centre_p_rho_alpha.xy", "centre_U_vorticity.xy", "across_p_rho_alpha.xy",
                                            "across_U_vorticity.xy"}));
    for (const auto& e : fs::directory_iterator(dir.path() / "postProcessing" / "profiles"))
    {
        EXPECT_EQ(e.path().filename().string(), "0.25") << "left behind";
    }

    const auto expected = fo.sampler().sample(state);
    const auto& sets = fo.sampler().sets();
    for (const auto& r : expected)
    {
        const std::size_t nc = sets[r.set].axis() == SampleSet::Axis::xyz ? 3 : 1;
        const std::string set = sets[r.set].name();
        const auto scalars = readRaw(out / (set + "_p_rho_alpha.xy"), nc + 3);
        const auto vectors = readRaw(out / (set + "_U_vorticity.xy"), nc + 6);
        ASSERT_EQ(scalars.size(), r.points.size());
        ASSERT_EQ(vectors.size(), r.points.size());
        for (std::size_t k = 0; k < r.points.size(); ++k)
        {
            const Vector x = sets[r.set].points()[r.points[k]];
            if (nc == 3)
            {
                EXPECT_EQ(scalars[k][0], x.x);
                EXPECT_EQ(scalars[k][1], x.y);
                EXPECT_EQ(scalars[k][2], x.z);
            }
            else
            {
                EXPECT_EQ(scalars[k][0], sets[r.set].distance(r.points[k]));
                EXPECT_NEAR(scalars[k][0], mag(x - sets[r.set].start()), 1e-15);
            }
            EXPECT_EQ(vectors[k][0], scalars[k][0]);
            for (std::size_t q = 0; q < 3; ++q)
            {
                EXPECT_EQ(scalars[k][nc + q], r.scalars[q][k]);
            }
            for (std::size_t q = 0; q < 2; ++q)
            {
                for (int c = 0; c < 3; ++c)
                {
                    EXPECT_EQ(vectors[k][nc + 3 * q + static_cast<std::size_t>(c)], r.vectors[q][k][c]);
                }
            }
            // The hydrostatic pressure is smooth: the profile is close to it.
            EXPECT_NEAR(scalars[k][nc], 1000 * 9.81 * (2 - x.y), 1000 * 9.81 * 0.01 * dp);
        }
    }
    // Plain numbers separated by single spaces, one line per point.
    const std::string text = slurp(out / "across_p_rho_alpha.xy");
    EXPECT_EQ(text.rfind("0 ", 0), 0u) << text;  // the distance of the first point
    EXPECT_EQ(text.find("  "), std::string::npos);
    EXPECT_EQ(text.find('\t'), std::string::npos);
    EXPECT_EQ(text.back(), '\n');
}

// Sampling a new time replaces that time's folder as a whole.
TEST(LineSampler, RewritingATimeReplacesIt)
{
    TempDir dir;
    ParticleFields f;
    addLattice(f, 10, 10, dp, Vector(), fluid, [](const Vector&, Vector&, double&, double& p, int&) { p = 1; });
    LineSampler s = sampler("(p)", "(" + line("l", "x", Vector(0.2, 0.5, 0), Vector(0.8, 0.5, 0), 3) + ")");
    const std::string out = dir.str() + "/postProcessing/s/0";
    writeText(out + "/stale.xy", "old\n");
    const auto written = s.write(s.sample(makeState(f)), out);
    EXPECT_EQ(written, (std::vector<std::string>{out + "/l_p.xy"}));
    EXPECT_FALSE(fs::exists(out + "/stale.xy"));
    EXPECT_EQ(readRaw(out + "/l_p.xy", 2).size(), 3u);
}

// A 2-D case ignores z: a line drawn at z = 0.5 samples the plane z = 0.
TEST(LineSampler, TwoDimensionalCasesIgnoreZ)
{
    ParticleFields f;
    addLattice(f, 10, 10, dp, Vector(), fluid, [](const Vector& x, Vector&, double&, double& p, int&) { p = x.x * x.y; });
    LineSampler s = sampler("(p)", "(" + line("flat", "xyz", Vector(0.2, 0.3, 0), Vector(0.8, 0.6, 0), 5) + " "
                                       + line("raised", "xyz", Vector(0.2, 0.3, 0.5), Vector(0.8, 0.6, 0.5), 5) + ")");
    const auto r = s.sample(makeState(f));
    ASSERT_EQ(r[1].points.size(), 5u);
    EXPECT_EQ(r[0].scalars[0], r[1].scalars[0]);
}

// 3-D: constants exact, a linear field exact at a lattice symmetry point,
// and periodic in z.
TEST(LineSampler, ThreeDimensions)
{
    ParticleFields f;
    const double h = 1.3 * dp;
    for (int k = 0; k < 10; ++k)
    {
        for (int j = 0; j < 10; ++j)
        {
            for (int i = 0; i < 10; ++i)
            {
                const Vector x((i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp);
                f.append(x, Vector(3, 0, 1 + 2 * x.z), 1000, 7, 1000 * dp * dp * dp, h, 0, fluid);
            }
        }
    }
    PeriodicBox box;
    box.periodic[2] = true;
    box.max = Vector(1, 1, 1);
    const RunState state{f, 0, 0, "0", true, ".", 3, [](double r, double hh) { return WendlandC2Kernel<3>::W(r, hh); },
                         2.0, box};
    LineSampler s = sampler("(U p)", "(" + line("l", "z", Vector(0.5, 0.5, 0.3), Vector(0.5, 0.5, 0.7), 5) + " "
                                         + line("wrap", "z", Vector(0.5, 0.5, 0.98), Vector(0.5, 0.5, 1.02), 2) + ")");
    const auto r = s.sample(state);
    ASSERT_EQ(r[0].points.size(), 5u);
    for (std::size_t q = 0; q < 5; ++q)
    {
        const double z = s.sets()[0].points()[q].z;
        EXPECT_LE(std::abs(r[0].scalars[0][q] - 7), 7e-12);
        EXPECT_LE(std::abs(r[0].vectors[0][q].x - 3), 3e-12);
        EXPECT_LE(std::abs(r[0].vectors[0][q].z - (1 + 2 * z)), 3e-12) << "z = " << z;
    }
    // Across the periodic ends U_z jumps from 3 to 1: the samples there mix both.
    ASSERT_EQ(r[1].points.size(), 2u);
    EXPECT_GT(r[1].vectors[0][0].z, 1.2);
    EXPECT_LT(r[1].vectors[0][0].z, 2.8);
}
