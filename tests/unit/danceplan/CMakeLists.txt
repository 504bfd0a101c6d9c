duet_add_test(danceplan_tests
  SOURCES test_appendix.cpp test_plan_xml.cpp test_generate.cpp test_properties.cpp test_bad_files.cpp
          test_waltz.cpp test_check.cpp test_plan_scan.cpp test_dances.cpp test_move_end.cpp test_moves.cpp
  LIBS duet_danceplan_core
  NEEDS appendix)
