# duet_add_plugin(NAME SOURCES file... [LIBS target...])
#
# A duet plug-in: a MODULE library with hidden visibility, no undefined symbols (-z defs),
# a version script that exports only `duet_plugin_entry`, written to the plug-in folder
# (build/lib/duet/plugins in this tree), with an $ORIGIN RPATH so the build tree runs like
# an install. Works in this tree and, through find_package(duet), outside it.
set(_DUET_PLUGIN_MAP ${CMAKE_CURRENT_LIST_DIR}/plugin.map)

function(duet_add_plugin name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBS" ${ARGN})
  if(NOT P_SOURCES)
    message(FATAL_ERROR "duet_add_plugin(${name}): no SOURCES given")
  endif()
  set(target duet_plugin_${name})
  add_library(${target} MODULE ${P_SOURCES})
  if(TARGET libduet)
    target_link_libraries(${target} PRIVATE libduet ${P_LIBS})
  else()
    target_link_libraries(${target} PRIVATE duet::libduet ${P_LIBS})
  endif()
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${name}
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    C_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    BUILD_RPATH "$ORIGIN/../.."
    INSTALL_RPATH "$ORIGIN/../..")
  if(DEFINED DUET_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DUET_PLUGIN_OUTPUT_DIR})
  endif()
  target_link_options(${target} PRIVATE -Wl,-z,defs -Wl,--version-script=${_DUET_PLUGIN_MAP})
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${_DUET_PLUGIN_MAP})
  if(NOT DEFINED DUET_PLUGIN_INSTALL_DIR)
    set(DUET_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/duet/plugins)
  endif()
  install(TARGETS ${target} LIBRARY DESTINATION ${DUET_PLUGIN_INSTALL_DIR})
endfunction()
