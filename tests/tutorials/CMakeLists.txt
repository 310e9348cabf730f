# Each tutorial's short version as a regression test: it runs the real
# applications and fails when the error against the exact solution exceeds
# the tutorial's own bound (the instability tutorials: both models reach the
# end time and the instability grows).
foreach(case twoPhase/poiseuilleTwoPhase twoPhase/couetteTwoPhase twoPhase/shearWave twoPhase/couetteStartup
             twoPhase/layeredChannel
             multiphase/rayleighTaylor multiphase/kelvinHelmholtz
             openBoundaries/poiseuilleInletOutlet openBoundaries/oilWaterPipe)
    string(REPLACE "/" "_" name ${case})
    add_test(NAME tutorial_${name}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial ${PROJECT_SOURCE_DIR}/tutorials/${case}
                ${CMAKE_CURRENT_BINARY_DIR}/${name})
    # One OpenMP thread: ctest -j N then runs N threads on N cores. A CI run
    # that let each tutorial take every core timed out (spinning OpenMP
    # barriers on shared cores); the solver tests cover the threaded loops.
    set_tests_properties(tutorial_${name} PROPERTIES LABELS tutorial TIMEOUT 600
                         ENVIRONMENT OMP_NUM_THREADS=1)
endforeach()

# The channel flows with the Verlet scheme: its leapfrog is unstable for
# viscous diffusion unless the Euler steps come often enough
# (verletEulerInterval); the same error bounds as the symplectic runs.
foreach(case twoPhase/poiseuilleTwoPhase twoPhase/couetteTwoPhase)
    string(REPLACE "/" "_" name ${case})
    add_test(NAME tutorial_${name}_verlet
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial ${PROJECT_SOURCE_DIR}/tutorials/${case}
                ${CMAKE_CURRENT_BINARY_DIR}/${name}_verlet timeScheme=verlet)
    set_tests_properties(tutorial_${name}_verlet PROPERTIES LABELS tutorial TIMEOUT 600
                         ENVIRONMENT OMP_NUM_THREADS=1)
endforeach()

# The analysis scripts' own tests: synthetic runs with known errors, so that
# a tutorial's figures rest on a script that is itself checked.
foreach(script twoPhase/analysis/test_exact.py twoPhase/analysis/test_couetteStartup.py
               twoPhase/analysis/test_layeredChannel.py twoPhase/analysis/test_layeredChannelTwin.py
               openBoundaries/oilWaterPipe/test_makeCase.py multiphase/analysis/test_rayleighTaylor.py
               multiphase/analysis/test_shearLayerTheory.py multiphase/analysis/test_interfaceQuality.py
               multiphase/analysis/test_eigenmodeStart.py multiphase/analysis/test_kelvinHelmholtz.py
               multiphase/analysis/test_interfaceSnapshots.py multiphase/rayleighTaylor/test_makeInterFoam.py
               openBoundaries/analysis/test_oilWaterPipe.py)
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME analysis_${name} COMMAND /usr/bin/python3 -B ${PROJECT_SOURCE_DIR}/tutorials/${script})
    set_tests_properties(analysis_${name} PROPERTIES LABELS analysis TIMEOUT 120)
endforeach()

# The helpers that carry runs to the GPU host and back: a synthetic run.
add_test(NAME benchmarks_continueRuns COMMAND ${PROJECT_SOURCE_DIR}/benchmarks/test_continueRuns)
set_tests_properties(benchmarks_continueRuns PROPERTIES LABELS analysis TIMEOUT 60)
