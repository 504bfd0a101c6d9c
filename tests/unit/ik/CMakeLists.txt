duet_add_test(ik_tests
  SOURCES test_arm.cpp test_swivel_limits.cpp test_blend.cpp test_hands.cpp test_turn_lift.cpp test_clearance.cpp
  LIBS duet_ik_core)
