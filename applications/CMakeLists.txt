if(SPH_BUILD_UTILITIES)
    add_subdirectory(utilities/preProcessing/sphParticles)
    add_subdirectory(utilities/postProcessing/sphToVTK)
endif()
