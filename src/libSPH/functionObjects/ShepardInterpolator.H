#pragma once
// Interpolation of particle fields at arbitrary points by the Shepard-
// normalised kernel sum over the FLUID particles only:
//
//   A(x) = sum_j A_j W(|x - x_j|, h_j) V_j / sum_j W(|x - x_j|, h_j) V_j,  V_j = m_j/rho_j
//
// Boundary particles are left out because their fields (wall velocity, the
// pressure a dynamic boundary builds up) are not fluid values. Normalising
// by the kernel sum makes the result exact for constant fields and keeps it
// right near free surfaces and walls, where the support is not filled.
//
// The particles are binned here rather than in a CellList, because the
// points need not lie among the particles and a periodic period may hold
// fewer than three supports: periodic directions are handled by summing
// over every image of the point that can reach a particle, which is exact
// whatever the period.
#include "CellList.H"
#include "ParticleFields.H"

#include <array>
#include <functional>
#include <vector>

namespace sph
{

class ShepardInterpolator
{
public:
    struct Weight
    {
        int particle;  // index into the ParticleFields
        double w;      // W(|x - x_j|, h_j) m_j / rho_j
    };

    // Bins the fluid particles of f, which must outlive this object.
    // W and support (in units of h) are the run's kernel. Only the first
    // `dimensions` coordinates count in distances (2-D: z is ignored).
    // withWalls: the wall particles are binned too (the sampler weighs them
    // with their no-slip velocity; see RunState::noSlipWalls).
    ShepardInterpolator(const ParticleFields& f, std::function<double(double r, double h)> W, double support,
                        const PeriodicBox& periodic, int dimensions, bool withWalls = false);

    // Fills out with the weights of every fluid particle (every periodic
    // image) whose support holds x and returns their sum; 0 means that no
    // fluid particle reaches x, where nothing can be interpolated.
    double weights(const Vector& x, std::vector<Weight>& out) const;

    std::size_t nFluid() const { return particle_.size(); }

private:
    void addCellRange(const Vector& y, std::vector<Weight>& out, double& sum) const;

    std::function<double(double, double)> W_;
    double support_;
    PeriodicBox box_;
    int dims_;

    // The fluid particles in cell order: index, wrapped position, support
    // radius and volume, so a query touches only contiguous memory.
    std::vector<int> particle_;
    std::vector<Vector> x_;
    std::vector<double> h_;
    std::vector<double> volume_;
    std::vector<int> cellStart_;

    Vector lo_, hi_;            // bounding box of the wrapped positions
    double cell_ = 1;           // cell edge, >= the largest support radius
    double radiusMax_ = 0;
    std::array<int, 3> n_{{1, 1, 1}};
};

} // namespace sph
