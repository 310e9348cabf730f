file(GLOB TEST_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_executable(testSolver ${TEST_SOLVER_SOURCES})
target_link_libraries(testSolver SPH GTest::gtest_main)
set_target_properties(testSolver PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# Two OpenMP threads, so the parallel loops run as in use; PROCESSORS tells
# ctest -j not to oversubscribe the cores (spinning threads crawl then).
gtest_discover_tests(testSolver PROPERTIES ENVIRONMENT OMP_NUM_THREADS=2 PROCESSORS 2)
