duet_add_test(stepspace_tests
  SOURCES test_contacts.cpp test_steps.cpp test_step_database.cpp
  LIBS duet_stepspace_core
  NEEDS mocap)
