file(GLOB TEST_FIELDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_executable(testFields ${TEST_FIELDS_SOURCES})
target_link_libraries(testFields SPH GTest::gtest_main)
set_target_properties(testFields PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# One thread each: ctest -j N runs N of these at once.
gtest_discover_tests(testFields PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
