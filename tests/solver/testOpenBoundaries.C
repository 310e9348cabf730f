// Open boundaries, unit by unit: the zone geometry, the transfer of
// particles at the planes (conversion, recycling, removal, the mass
// counters) and the buffer state extrapolated from the fluid.
#include "CellList.H"
#include "OpenBoundaries.H"
#include "OpenBoundaryState.H"
#include "ParticleKind.H"
#include "TaitEquationOfState.H"
#include "WendlandC2Kernel.H"

#include <gtest/gtest.h>

using namespace sph;

namespace
{

// An inlet at x = 0 (buffer in x < 0) and an outlet at x = 1 (buffer in
// x > 1), sections 0 <= y <= 0.4, buffers 0.3 deep.
std::vector<OpenBoundaryZone> twoZones()
{
    OpenBoundaryZone in;
    in.type = OpenBoundaryType::inlet;
    in.origin = Vector(0, 0.2, 0);
    in.normal = Vector(-1, 0, 0);
    in.tangent1 = Vector(0, -1, 0);
    in.tangent2 = Vector(0, 0, 1);
    in.halfWidth1 = 0.2;
    in.depth = 0.3;
    OpenBoundaryZone out = in;
    out.type = OpenBoundaryType::outlet;
    out.origin = Vector(1, 0.2, 0);
    out.normal = Vector(1, 0, 0);
    out.tangent1 = Vector(0, 1, 0);
    return {in, out};
}

ParticleFields particles(const std::vector<std::pair<Vector, ParticleKind>>& list)
{
    ParticleFields f;
    f.phaseNames = {"liquid"};
    for (const auto& p : list)
    {
        f.append(p.first, Vector(0.5, 0, 0), 1000, 0, 0.01, 0.13, 0, static_cast<int>(p.second));
    }
    return f;
}

} // namespace

TEST(OpenBoundaryZone, distanceMirrorAndBuffer)
{
    const OpenBoundaryZone in = twoZones()[0];
    EXPECT_DOUBLE_EQ(in.distance(Vector(-0.1, 0.3, 0)), 0.1);
    EXPECT_TRUE(in.inBuffer(Vector(-0.1, 0.3, 0), 1e-9));
    EXPECT_FALSE(in.inBuffer(Vector(0.1, 0.3, 0), 1e-9)) << "the fluid side";
    EXPECT_FALSE(in.inBuffer(Vector(-0.1, 0.45, 0), 1e-9)) << "beside the section";
    EXPECT_FALSE(in.inBuffer(Vector(-0.35, 0.3, 0), 1e-9)) << "beyond the depth";
    const Vector m = in.mirror(Vector(-0.1, 0.3, 0));
    EXPECT_NEAR(m.x, 0.1, 1e-15);
    EXPECT_DOUBLE_EQ(m.y, 0.3);
    EXPECT_EQ(in.ramp(0.0), 1.0) << "no ramp";
    OpenBoundaryZone ramped = in;
    ramped.rampTime = 2;
    EXPECT_DOUBLE_EQ(ramped.ramp(0.5), 0.25);
    EXPECT_DOUBLE_EQ(ramped.ramp(3), 1.0);
}

TEST(OpenBoundaryTransfer, convertsRecyclesAndRemoves)
{
    OpenBoundaryTransfer t(twoZones(), 0.1);
    ParticleFields f = particles({
        {Vector(0.01, 0.1, 0), ParticleKind::inlet},    // crossed into the domain: fluid, and a new inlet particle
        {Vector(-0.05, 0.1, 0), ParticleKind::inlet},   // still in the buffer
        {Vector(0.5, 0.2, 0), ParticleKind::fluid},     // inside: unchanged
        {Vector(1.05, 0.2, 0), ParticleKind::fluid},    // entered the outlet buffer: outlet
        {Vector(1.35, 0.2, 0), ParticleKind::outlet},   // past the outlet buffer: removed
        {Vector(-0.2, 0.3, 0), ParticleKind::fluid},    // pushed deep (> depth/2) into the inlet buffer: removed
        {Vector(0.5, 0.2, 0), ParticleKind::wall},      // walls are never touched
        {Vector(-0.02, 0.3, 0), ParticleKind::fluid},   // a shallow intrusion: stays fluid
    });
    t.prepare(f);
    ASSERT_EQ(f.extraVectors.count(inletVelocityName()), 1u);
    EXPECT_EQ(f.extraVectors[inletVelocityName()][0].x, 0.5) << "the inlet velocity is the generated U";
    EXPECT_EQ(f.extraVectors[inletVelocityName()][2].x, 0.0);
    t.transfer(f);
    ASSERT_EQ(f.size(), 7u);
    const int fluid = static_cast<int>(ParticleKind::fluid);
    EXPECT_EQ(f.kind[0], fluid);
    EXPECT_EQ(f.kind[1], static_cast<int>(ParticleKind::inlet));
    EXPECT_EQ(f.kind[2], fluid);
    EXPECT_EQ(f.kind[3], static_cast<int>(ParticleKind::outlet));
    EXPECT_EQ(f.kind[4], static_cast<int>(ParticleKind::wall));
    EXPECT_EQ(f.kind[5], fluid) << "the shallow intrusion";
    EXPECT_EQ(f.position[5].x, -0.02);
    // The new inlet particle: one buffer depth behind the one that crossed,
    // with its velocity and inlet velocity.
    EXPECT_EQ(f.kind[6], static_cast<int>(ParticleKind::inlet));
    EXPECT_NEAR(f.position[6].x, 0.01 - 0.3, 1e-15);
    EXPECT_EQ(f.position[6].y, 0.1);
    EXPECT_EQ(f.extraVectors[inletVelocityName()][6].x, 0.5);
    const OpenBoundaryCounts& c = t.totals();
    EXPECT_DOUBLE_EQ(c.massCrossed[0], 0.01 - 0.01) << "one particle in, one pushed back";
    EXPECT_DOUBLE_EQ(c.massCrossed[1], 0.01);
    EXPECT_EQ(c.created[0], 1);
    EXPECT_EQ(c.removed[0], 1);
    EXPECT_EQ(c.removed[1], 1);
}

TEST(OpenBoundaryTransfer, anOutletParticleComingBackBecomesFluid)
{
    OpenBoundaryTransfer t(twoZones(), 0.1);
    ParticleFields f = particles({{Vector(0.98, 0.2, 0), ParticleKind::outlet}});
    t.prepare(f);
    t.transfer(f);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f.kind[0], static_cast<int>(ParticleKind::fluid));
    EXPECT_DOUBLE_EQ(t.totals().massCrossed[1], -0.01);
}

// A fluid at rest at uniform pressure p0 and speed (0.2, 0): the inlet
// buffer particle takes p0 (as density) and its prescribed velocity; the
// outlet one the fluid's velocity and the prescribed pressure.
TEST(OpenBoundaryState, extrapolatesPressureToInletsAndVelocityToOutlets)
{
    using K = WendlandC2Kernel<2>;
    const double dp = 0.02, h = 1.3 * dp, p0 = 50;
    PhaseTable phases;
    phases.n = 1;
    phases.phase[0].rho0 = 1000;
    phases.phase[0].gamma = 7;
    phases.phase[0].B = 1000 * 100 / 7.0;
    const TaitEquationOfState eos(1000, 7, phases.phase[0].B);
    std::vector<OpenBoundaryZone> zones = twoZones();
    zones[1].pressure = 10;
    std::vector<PackedParticle> P;
    std::vector<Vector> x;
    for (int i = -15; i < 65; ++i)
        for (int j = 0; j < 20; ++j)
        {
            const Vector xi((i + 0.5) * dp, (j + 0.5) * dp, 0);
            const bool in = xi.x < 0, out = xi.x > 1;
            const int kind = static_cast<int>(in ? ParticleKind::inlet : (out ? ParticleKind::outlet : ParticleKind::fluid));
            P.push_back({xi, h, Vector(0.2, 0, 0), eos.density(p0), p0, 10, 1000 * dp * dp, 0, kind});
            x.push_back(xi);
        }
    PeriodicBox box;
    CellList cells;
    cells.build(x, K::support * h, box, 2);
    const NeighbourGrid grid = cells.view();
    int checked = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const int z = bufferZoneOf(P[i].x, zones.data(), 2, 1e-9);
        if (z < 0 || P[i].x.y < 0.05 || P[i].x.y > 0.35)
        {
            continue;
        }
        const BufferState s = bufferStateOf<K>(static_cast<int>(i), zones[static_cast<std::size_t>(z)], grid, P.data(),
                                               phases, Vector(), h, Vector(0.7, 0, 0), 1.0);
        if (z == 0)
        {
            EXPECT_NEAR(eos.pressure(s.rho), p0, 1e-9) << "inlet particle " << i;
            EXPECT_EQ(s.u.x, 0.7) << "the prescribed inlet velocity";
        }
        else
        {
            EXPECT_NEAR(eos.pressure(s.rho), 10, 1e-9) << "outlet particle " << i;
            EXPECT_NEAR(s.u.x, 0.2, 1e-12) << "the fluid's velocity";
        }
        ++checked;
    }
    EXPECT_GT(checked, 100);
}
