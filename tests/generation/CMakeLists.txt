file(GLOB TEST_GENERATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_executable(testGeneration ${TEST_GENERATION_SOURCES})
target_link_libraries(testGeneration SPHtools GTest::gtest_main)
set_target_properties(testGeneration PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# One thread each: ctest -j N runs N of these at once.
gtest_discover_tests(testGeneration PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
