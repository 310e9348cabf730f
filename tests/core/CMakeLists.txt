file(GLOB TEST_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_executable(testCore ${TEST_CORE_SOURCES})
target_link_libraries(testCore SPH GTest::gtest_main)
set_target_properties(testCore PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(testCore PRIVATE SPH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# One thread each: ctest -j N runs N of these at once.
gtest_discover_tests(testCore PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
