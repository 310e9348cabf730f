# The GPU tests need no GoogleTest, so that they build on a GPU host that has
# only CMake and nvcc; they skip (exit 77) where no GPU is present.
add_executable(gpuPhysicsFunctions gpuPhysicsFunctions.cu)
target_link_libraries(gpuPhysicsFunctions SPH)
set_target_properties(gpuPhysicsFunctions PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME gpuPhysicsFunctions COMMAND gpuPhysicsFunctions)
set_tests_properties(gpuPhysicsFunctions PROPERTIES SKIP_RETURN_CODE 77 LABELS gpu)

add_executable(gpuThrustScratch gpuThrustScratch.cu)
target_link_libraries(gpuThrustScratch SPH)
set_target_properties(gpuThrustScratch PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME gpuThrustScratch COMMAND gpuThrustScratch)
set_tests_properties(gpuThrustScratch PROPERTIES SKIP_RETURN_CODE 77 LABELS gpu)

add_executable(gpuRecordCursor gpuRecordCursor.cu)
target_link_libraries(gpuRecordCursor SPH)
set_target_properties(gpuRecordCursor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME gpuRecordCursor COMMAND gpuRecordCursor)
set_tests_properties(gpuRecordCursor PROPERTIES SKIP_RETURN_CODE 77 LABELS gpu)

add_executable(sphCompareFields sphCompareFields.C)
target_link_libraries(sphCompareFields SPH)
set_target_properties(sphCompareFields PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME gpuCompareBackends COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compareBackends)
set_tests_properties(gpuCompareBackends PROPERTIES SKIP_RETURN_CODE 77 LABELS gpu
                     ENVIRONMENT "SPH_COMPARE_FIELDS=${CMAKE_CURRENT_BINARY_DIR}/sphCompareFields")

# sphCompareFields -matchPositions on the CPU (no GPU needed): runs that
# differ only in the particles' order agree by position, not by index.
add_test(NAME compareFieldsByPosition
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compareFieldsByPosition ${CMAKE_CURRENT_BINARY_DIR}/sphCompareFields)
