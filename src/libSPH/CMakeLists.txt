# libSPH: the library core. Standard library, OpenMP and CUDA only, so that it
# builds on a GPU host without a package registry.
file(GLOB SPH_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/core/*.C
    ${CMAKE_CURRENT_SOURCE_DIR}/boundaries/*.C
    ${CMAKE_CURRENT_SOURCE_DIR}/fields/*.C
    ${CMAKE_CURRENT_SOURCE_DIR}/kernels/*.C
    ${CMAKE_CURRENT_SOURCE_DIR}/models/*.C
    ${CMAKE_CURRENT_SOURCE_DIR}/neighbours/*.C
    ${CMAKE_CURRENT_SOURCE_DIR}/solver/*.C
    ${CMAKE_CURRENT_SOURCE_DIR}/functionObjects/*.C)

# The CUDA backend (backends/cuda): the same per-particle functions in
# kernels; built whenever nvcc is present, run only where a GPU is.
if(SPH_HAVE_CUDA)
    file(GLOB SPH_CUDA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/backends/cuda/*.cu)
    list(APPEND SPH_SOURCES ${SPH_CUDA_SOURCES})
endif()

add_library(SPH SHARED ${SPH_SOURCES})
if(SPH_HAVE_CUDA)
    target_compile_definitions(SPH PRIVATE SPH_HAVE_CUDA)
    target_include_directories(SPH PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/backends/cuda)
    # constexpr std:: members (std::array, std::max) in device code; the
    # host compiler keeps its own warnings.
    target_compile_options(SPH PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr>)
    set_target_properties(SPH PROPERTIES CUDA_RUNTIME_LIBRARY Static)
    # The pair kernels' single-precision division and square root as the
    # hardware's approximations (2 ulp) and float subnormals flushed: the
    # float rates do about twelve divisions a pair, each a long IEEE
    # sequence otherwise (the 3-D float rates kernel: 44 kB of code
    # against 33 kB). Only `precision float` computes in single precision;
    # the double kernels are untouched (doc/cuda.md, "Precision").
    file(GLOB SPH_CUDA_PAIR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/backends/cuda/cudaEvaluators*.cu)
    set_source_files_properties(${SPH_CUDA_PAIR_SOURCES} PROPERTIES COMPILE_OPTIONS
                                "-prec-div=false;-prec-sqrt=false;-ftz=true")
endif()
target_include_directories(SPH PUBLIC
    ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/core
    ${CMAKE_CURRENT_SOURCE_DIR}/boundaries
    ${CMAKE_CURRENT_SOURCE_DIR}/fields
    ${CMAKE_CURRENT_SOURCE_DIR}/kernels
    ${CMAKE_CURRENT_SOURCE_DIR}/models
    ${CMAKE_CURRENT_SOURCE_DIR}/neighbours
    ${CMAKE_CURRENT_SOURCE_DIR}/solver
    ${CMAKE_CURRENT_SOURCE_DIR}/functionObjects)
target_link_libraries(SPH PUBLIC OpenMP::OpenMP_CXX)
target_compile_definitions(SPH PUBLIC SPH_VERSION="${PROJECT_VERSION}")
# SPH_ONLY_VARIANT=dim,kernel,index: the particle loops of that one
# combination alone (InteractionFeatures.H, isCompiledCombination), to time
# what the full list costs a run (benchmarks/variantCost); empty: all.
set(SPH_ONLY_VARIANT "" CACHE STRING "Compile the particle loops of one combination only: dim,kernel,index (empty: all)")
if(SPH_ONLY_VARIANT)
    string(REPLACE "," ";" onlyVariant "${SPH_ONLY_VARIANT}")
    list(LENGTH onlyVariant onlyVariantLength)
    if(NOT onlyVariantLength EQUAL 3)
        message(FATAL_ERROR "SPH_ONLY_VARIANT must be dim,kernel,index (e.g. 3,0,4), not '${SPH_ONLY_VARIANT}'")
    endif()
    list(GET onlyVariant 0 onlyDim)
    list(GET onlyVariant 1 onlyKernel)
    list(GET onlyVariant 2 onlyIndex)
    # the ranges of InteractionFeatures.H: a combination outside them would compile no loop at all
    if(NOT onlyDim MATCHES "^[23]$" OR NOT onlyKernel MATCHES "^[012]$" OR NOT onlyIndex MATCHES "^[0-9]+$"
       OR onlyIndex GREATER 119)
        message(FATAL_ERROR "SPH_ONLY_VARIANT '${SPH_ONLY_VARIANT}': dim 2 or 3, kernel 0-2, index 0-119")
    endif()
    target_compile_definitions(SPH PRIVATE SPH_ONLY_VARIANT_DIM=${onlyDim} SPH_ONLY_VARIANT_KERNEL=${onlyKernel}
                                           SPH_ONLY_VARIANT_INDEX=${onlyIndex})
    message(STATUS "Particle loops of one combination only: dim ${onlyDim}, kernel ${onlyKernel}, index ${onlyIndex}")
endif()
add_dependencies(SPH sphGitCommit)
target_include_directories(SPH PRIVATE ${SPH_GENERATED_DIR})
