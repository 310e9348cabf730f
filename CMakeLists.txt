# Top-level build of the SPH toolkit. Allwmake drives this file; see doc/building.md.
cmake_minimum_required(VERSION 3.18)
project(sphFoam VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Applications go to <top>/bin (next to bin/tools), libraries to <top>/lib,
# so that etc/bashrc only has to put one folder on PATH.
set(SPH_BIN_DIR ${PROJECT_SOURCE_DIR}/bin CACHE PATH "Where applications are placed")
set(SPH_LIB_DIR ${PROJECT_SOURCE_DIR}/lib CACHE PATH "Where libraries are placed")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${SPH_BIN_DIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${SPH_LIB_DIR})
set(CMAKE_BUILD_RPATH ${SPH_LIB_DIR})

option(SPH_BUILD_UTILITIES "Build the pre/post-processing utilities (need VTK, muparser, Boost)" ON)
option(SPH_BUILD_TESTS "Build the GoogleTest suite" ON)
set(SPH_CUDA "AUTO" CACHE STRING "Build the CUDA sources: ON, OFF or AUTO (when nvcc is found)")
set(SPH_CUDA_ARCHITECTURES "90" CACHE STRING "CUDA architectures to build for (90 = H100)")

add_compile_options(-Wall -Wextra)

# The commit each binary is built from, printed in every banner and recorded
# beside measured figures in doc/: regenerated at every build, not only at
# configure time, so that a plain `cmake --build` never reports a stale one.
set(SPH_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(sphGitCommit ALL
    COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${SPH_GENERATED_DIR}/sphGitCommit.H
            -P ${PROJECT_SOURCE_DIR}/cmake/gitCommit.cmake
    BYPRODUCTS ${SPH_GENERATED_DIR}/sphGitCommit.H
    COMMENT "Recording the source commit")

find_package(OpenMP REQUIRED COMPONENTS CXX)

set(SPH_HAVE_CUDA OFF)
if(NOT SPH_CUDA STREQUAL "OFF")
    include(CheckLanguage)
    check_language(CUDA)
    if(CMAKE_CUDA_COMPILER)
        set(CMAKE_CUDA_ARCHITECTURES ${SPH_CUDA_ARCHITECTURES})
        enable_language(CUDA)
        set(CMAKE_CUDA_STANDARD 17)
        set(CMAKE_CUDA_STANDARD_REQUIRED ON)
        set(SPH_HAVE_CUDA ON)
        message(STATUS "CUDA sources will be built for sm_${SPH_CUDA_ARCHITECTURES}")
    elseif(SPH_CUDA STREQUAL "ON")
        message(FATAL_ERROR "SPH_CUDA=ON but no CUDA compiler (nvcc) was found")
    else()
        message(STATUS "nvcc not found: CUDA sources are skipped")
    endif()
endif()

add_subdirectory(src/libSPH)
if(SPH_BUILD_UTILITIES)
    add_subdirectory(src/libSPHtools)
endif()
add_subdirectory(applications)
add_subdirectory(benchmarks/sphBenchCase)

enable_testing()
if(SPH_BUILD_TESTS)
    add_subdirectory(tests)
endif()
# The GPU tests need no GoogleTest, so that they build on a GPU host that has
# only CMake and nvcc; they skip (exit 77) where no GPU is present.
if(SPH_HAVE_CUDA)
    add_subdirectory(tests/gpu)
endif()
