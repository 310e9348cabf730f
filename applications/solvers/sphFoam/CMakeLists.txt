add_executable(sphFoam sphFoam.C)
target_link_libraries(sphFoam SPH)
