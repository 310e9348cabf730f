# Each tutorial's short version as a regression test: it runs the real
# applications and fails when the error against the exact solution exceeds
# the tutorial's own bound (the instability tutorials: both models reach the
# end time and the instability grows).
foreach(case twoPhase/poiseuilleTwoPhase twoPhase/couetteTwoPhase twoPhase/shearWave multiphase/rayleighTaylor multiphase/kelvinHelmholtz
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
