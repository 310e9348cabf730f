# testVtk: sphToVTK's writer, checked by reading its files back with VTK's
# own reader, and the application's error handling (run as a process).
if(NOT TARGET sphToVTK)
    return()  # utilities (VTK) not built
endif()
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

file(GLOB TEST_VTK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_executable(testVtk ${TEST_VTK_SOURCES})
target_link_libraries(testVtk PRIVATE sphVTKWriter GTest::gtest_main)
vtk_module_autoinit(TARGETS testVtk MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
set_target_properties(testVtk PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(testVtk PRIVATE SPH_TO_VTK_EXE="$<TARGET_FILE:sphToVTK>")
add_dependencies(testVtk sphToVTK)  # the tests run the executable
# One thread each: ctest -j N runs N of these at once.
gtest_discover_tests(testVtk PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
