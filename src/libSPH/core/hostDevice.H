#pragma once
// SPH_HD marks the small physics functions that both the OpenMP loops and the
// CUDA kernels call: one source for every formula.
#if defined(__CUDACC__)
#define SPH_HD __host__ __device__
#else
#define SPH_HD
#endif
