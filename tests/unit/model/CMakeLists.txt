# The model part of libduet (host/model): motion and forward kinematics, the two-bone solve, BVH,
# the plan-to-footprints conversion. The stepspace core provides realistic test motions (the
# procedural clips) and the danceplan core a generated plan; neither is under test here.
duet_add_test(model_tests SOURCES test_motion.cpp test_two_bone.cpp test_bvh.cpp test_footplan_convert.cpp
  LIBS libduet duet_stepspace_core duet_danceplan_core)
target_compile_definitions(model_tests PRIVATE DUET_HAVE_DANCEPLAN_CORE=1)
