# The applications run as a user runs them: exit status, messages, and
# what is (not) left on disk.
add_executable(testApplications testApplications.C testSolverApp.C testOpenBoundaryApp.C)
target_link_libraries(testApplications SPH GTest::gtest_main)
set_target_properties(testApplications PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(testApplications PRIVATE
    SPH_BIN_DIR="${SPH_BIN_DIR}"
    SPH_TUTORIALS_DIR="${PROJECT_SOURCE_DIR}/tutorials")
add_dependencies(testApplications sphParticles sphToVTK sphFoam)
# Two OpenMP threads, so the parallel loops run as in use; PROCESSORS tells
# ctest -j not to oversubscribe the cores (spinning threads crawl then).
gtest_discover_tests(testApplications PROPERTIES ENVIRONMENT OMP_NUM_THREADS=2 PROCESSORS 2)

# A build of one term combination's loops (SPH_ONLY_VARIANT): it runs its
# case, names its loop and refuses others. Builds the core once more
# (CPU only, one loop: about 30 s of 2 cores).
add_test(NAME oneVariantBuild COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/oneVariantBuild ${PROJECT_SOURCE_DIR})
set_tests_properties(oneVariantBuild PROPERTIES LABELS apps TIMEOUT 600 PROCESSORS 2)
