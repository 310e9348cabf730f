# Tests of libSPHtools: expressions and shapes. GTest and OpenMP are found at
# the top and tests/ levels.
include(GoogleTest)

add_executable(testTools
    testExpression.C
    testExpressionThreads.C
    testPrimitiveShapes.C
    testPolygonShape.C
    testCompositeShapes.C
)
target_link_libraries(testTools PRIVATE SPHtools GTest::gtest_main OpenMP::OpenMP_CXX)

# Keep test executables in the build tree rather than in <top>/bin with the
# applications.
set_target_properties(testTools PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# One thread each: ctest -j N runs N of these at once.
gtest_discover_tests(testTools PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
