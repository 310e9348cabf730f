# sphToVTK: particle time directories to VTK XML PolyData for ParaView.
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

# The writer is a library of its own so that tests/vtk can call it directly.
add_library(sphVTKWriter STATIC VTKParticleWriter.C)
target_include_directories(sphVTKWriter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphVTKWriter PUBLIC SPH VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
vtk_module_autoinit(TARGETS sphVTKWriter MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)

add_executable(sphToVTK sphToVTK.C)
target_link_libraries(sphToVTK PRIVATE sphVTKWriter)
vtk_module_autoinit(TARGETS sphToVTK MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
