duet_add_test(stepspace_tests
  SOURCES test_contacts.cpp test_steps.cpp test_step_database.cpp test_procedural_body.cpp
  LIBS duet_stepspace_core
  NEEDS mocap)
