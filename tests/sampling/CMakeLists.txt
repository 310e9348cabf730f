# Line sampling: the Shepard interpolation, the sets syntax and its errors,
# the raw files, the "sets" function object and the sphSample utility.
file(GLOB TEST_SAMPLING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_executable(testSampling ${TEST_SAMPLING_SOURCES})
target_link_libraries(testSampling SPH GTest::gtest_main)
set_target_properties(testSampling PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(testSampling PRIVATE SPH_SAMPLE_EXE="$<TARGET_FILE:sphSample>")
add_dependencies(testSampling sphSample)
# One thread each: ctest -j N runs N of these at once.
gtest_discover_tests(testSampling PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
