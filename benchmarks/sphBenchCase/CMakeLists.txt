# Core library only: it runs on the GPU host, which has no package registry.
add_executable(sphBenchCase sphBenchCase.C)
target_link_libraries(sphBenchCase SPH)
