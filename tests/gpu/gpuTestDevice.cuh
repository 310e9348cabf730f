#pragma once
// The GPU tests' first step: whether a CUDA device is there, and which one.
// Without one a test exits with skippedTest, which CTest reports as skipped
// (SKIP_RETURN_CODE in CMakeLists.txt), as on the GPU-less CI machine.
#include <cstdio>
#include <cuda_runtime.h>

inline constexpr int skippedTest = 77;

inline bool gpuPresent()
{
    int devices = 0;
    if (cudaGetDeviceCount(&devices) != cudaSuccess || devices == 0)
    {
        std::printf("no CUDA device: skipped\n");
        return false;
    }
    cudaDeviceProp prop;
    cudaGetDeviceProperties(&prop, 0);
    std::printf("Device: %s (sm_%d%d)\n", prop.name, prop.major, prop.minor);
    return true;
}
