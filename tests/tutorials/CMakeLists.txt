# Each tutorial's short version as a regression test: it runs the real
# applications and fails when the error against the exact solution exceeds
# the tutorial's own bound.
foreach(case twoPhase/poiseuilleTwoPhase twoPhase/couetteTwoPhase)
    string(REPLACE "/" "_" name ${case})
    add_test(NAME tutorial_${name}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial ${PROJECT_SOURCE_DIR}/tutorials/${case}
                ${CMAKE_CURRENT_BINARY_DIR}/${name})
    set_tests_properties(tutorial_${name} PROPERTIES LABELS tutorial TIMEOUT 600)
endforeach()
