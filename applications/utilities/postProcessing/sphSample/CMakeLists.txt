# sphSample needs only the library core, so it is built with the solver
# (no VTK, muparser or Boost).
add_executable(sphSample sphSample.C)
target_link_libraries(sphSample SPH)
