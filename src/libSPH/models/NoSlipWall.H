#pragma once
// The no-slip wall of Adami et al. (2012): the velocity a wall particle shows
// the fluid is the fluid's own, mirrored about the prescribed wall velocity
// (their eq. 23), so that the velocity field passes through the wall value
// midway between the last fluid and the first wall particle. Used by the
// particle loop and by the sampler, which reads the field the model defines.
#include "Vector.H"

namespace sph
{

SPH_HD inline Vector noSlipWallVelocity(const Vector& uWall, const Vector& uFluidAverage)
{
    return 2.0 * uWall - uFluidAverage;
}

} // namespace sph
