duet_add_test(motion_tests SOURCES test_motion.cpp test_two_bone.cpp LIBS libduet)
