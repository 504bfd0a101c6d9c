# The model part of libduet (host/model): motion and forward kinematics, the two-bone solve, BVH,
# the plan-to-footprints conversion, the beat clock. The stepspace core provides realistic test
# motions (the procedural clips), the danceplan core a generated plan, the midi core songs with
# tempo changes; test_beat_clock.cpp checks that ik and the viewer keep time on the one clock.
duet_add_test(model_tests
  SOURCES test_motion.cpp test_body_mesh.cpp test_two_bone.cpp test_leg.cpp test_bvh.cpp test_footplan_convert.cpp test_footplan_reach.cpp test_beat_clock.cpp
  LIBS libduet duet_stepspace_core duet_danceplan_core duet_midi_core duet_ik_core duet_viewer_core
  NEEDS mocap blender)
target_compile_definitions(model_tests PRIVATE DUET_HAVE_DANCEPLAN_CORE=1)
