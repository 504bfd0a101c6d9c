# danceplan: rules, moves, automatic generation and the danceplan file (thesis 3, 4.1, 9).
add_library(duet_danceplan_core STATIC
  xml_util.cpp moves.cpp rules.cpp model.cpp parts.cpp generate.cpp plan_xml.cpp plan_scan.cpp check.cpp summary.cpp
  steady_song.cpp)
target_link_libraries(duet_danceplan_core PUBLIC libduet PkgConfig::TINYXML2)
target_include_directories(duet_danceplan_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

duet_add_plugin(danceplan SOURCES plugin.cpp plugin_log.cpp wrap_danceplan.cpp wrap_Rules.cpp wrap_Moves.cpp wrap_DancePlan.cpp
  LIBS duet_danceplan_core)
