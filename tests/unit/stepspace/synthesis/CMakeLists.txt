# Footplan conversion, the footplan CSV file, StepSpace synthesis and its evaluation (stepspace).
set(SYNTHESIS_TEST_LIBS duet_stepspace_core)
if(TARGET duet_danceplan_core)
  # The synthesis goals are measured on a plan from the real generator when it is built.
  list(APPEND SYNTHESIS_TEST_LIBS duet_danceplan_core)
  set(SYNTHESIS_TEST_DEFS DUET_HAVE_DANCEPLAN_CORE=1)
endif()
duet_add_test(synthesis_tests
  SOURCES test_footplan_csv.cpp test_step_warp.cpp test_synthesis.cpp test_evaluate.cpp test_naturalness.cpp
          test_synthesis_follows.cpp test_synthesis_smooth.cpp test_synthesis_pivot.cpp
  LIBS ${SYNTHESIS_TEST_LIBS}
  NEEDS mocap)
if(SYNTHESIS_TEST_DEFS)
  target_compile_definitions(synthesis_tests PRIVATE ${SYNTHESIS_TEST_DEFS})
endif()
