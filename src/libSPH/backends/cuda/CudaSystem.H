#pragma once
// The CUDA backend (built when nvcc is present): the whole step on one GPU.
// This header is plain C++, so the solver and the factory include it
// without CUDA.
#include "ParticleSystem.H"

#include <memory>
#include <string>

namespace sph
{

// True when a CUDA device can be used; otherwise why says why not.
bool cudaDevicePresent(std::string* why);

std::unique_ptr<ParticleSystem> makeCudaSystem(ParticleFields fields, const SolverSettings& settings);

} // namespace sph
