# End-to-end tests: whole programs, run the way a user runs them.
add_test(NAME e2e.out_of_tree_plugin
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
# Sanitizer builds cannot load into an uninstrumented out-of-tree build; the normal build covers it.
set_tests_properties(e2e.out_of_tree_plugin PROPERTIES LABELS no-sanitizer)

# The main job, end to end (with the video; a few minutes).
add_test(NAME e2e.main_job
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/main_job.sh $<TARGET_FILE:duet> ${PROJECT_SOURCE_DIR} ${DUET_SHARED_DIR})
set_tests_properties(e2e.main_job PROPERTIES LABELS "no-sanitizer;long" TIMEOUT 1500)
