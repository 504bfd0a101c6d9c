# End-to-end tests: whole programs, run the way a user runs them.
add_test(NAME e2e.out_of_tree_plugin
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
# Sanitizer builds cannot load into an uninstrumented out-of-tree build; the normal build covers it.
set_tests_properties(e2e.out_of_tree_plugin PROPERTIES LABELS no-sanitizer)

# The main job, end to end (with the video; a few minutes).
add_test(NAME e2e.main_job
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/main_job.sh $<TARGET_FILE:duet> ${PROJECT_SOURCE_DIR} ${DUET_SHARED_DIR})
set_tests_properties(e2e.main_job PROPERTIES LABELS "no-sanitizer;long" TIMEOUT 1500)
# The main job on the CMU clips: skipped (77) when ../shared/mocap is absent.
add_test(NAME e2e.main_job_mocap
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/main_job.sh $<TARGET_FILE:duet> ${PROJECT_SOURCE_DIR} ${DUET_SHARED_DIR} mocap)
set_tests_properties(e2e.main_job_mocap PROPERTIES LABELS "no-sanitizer;long" TIMEOUT 900 SKIP_RETURN_CODE 77)

# The main job's outputs byte for byte against tests/e2e/golden.sha256 (seeds 3, 7 and 11): with
# the built-in steps, and with the CMU clips (skipped when ../shared/mocap is absent).
foreach(mode builtin mocap)
  add_test(NAME e2e.golden_${mode}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden.sh $<TARGET_FILE:duet> ${PROJECT_SOURCE_DIR} ${DUET_SHARED_DIR} ${mode})
  set_tests_properties(e2e.golden_${mode} PROPERTIES LABELS no-sanitizer SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()

# The window's sound without driver noise on standard error (under Xvfb; skipped without it).
add_test(NAME e2e.quiet_audio
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/quiet_audio.sh $<TARGET_FILE:duet> ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e.quiet_audio PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# The main job's window clicked under Xvfb with xdotool: the seed field and Regenerate (skipped
# without them).
add_test(NAME e2e.view_regenerate
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view_regenerate.sh $<TARGET_FILE:duet> ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e.view_regenerate PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
