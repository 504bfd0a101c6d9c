# libduet, one shared library in two parts (docs/architecture.md):
#  - model/: the vocabulary every plug-in shares (Song, DancePlan, BeatClock, Footplan and the
#    plan-to-footprints conversion, Skeleton and Motion, BVH, joint roles, the two-bone solve),
#    its headers in model/include/duet. Built as an object library WITHOUT the Lua headers on its
#    include path, so model code cannot use Lua: it is the domain, unit-testable on its own.
#  - core/: the host (plug-in loader, service registry, Lua state, the binding helpers of
#    duet/luax.h), its headers in include/duet.
# Every .cpp of a part belongs to it (a new vocabulary type is a header in model/include/duet and
# a file in model/).
file(GLOB DUET_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp)
add_library(duet_model OBJECT ${DUET_MODEL_SOURCES})
target_include_directories(duet_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/model/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# The audio decoder (duet/audio_file.h) is a static part of the model of its own, linked by the
# plug-ins that decode audio (midi, viewer), so that the host never loads libsndfile.
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET GLOBAL sndfile)
add_library(duet_audio_file STATIC model/audio/audio_file.cpp)
target_link_libraries(duet_audio_file PUBLIC libduet PkgConfig::SNDFILE)

file(GLOB DUET_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_library(libduet SHARED ${DUET_CORE_SOURCES} $<TARGET_OBJECTS:duet_model>)
add_library(duet::libduet ALIAS libduet)
set_target_properties(libduet PROPERTIES OUTPUT_NAME duet VERSION ${PROJECT_VERSION} SOVERSION 0
  EXPORT_NAME libduet)
target_include_directories(libduet PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/model/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(libduet PUBLIC PkgConfig::LUA PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(libduet PRIVATE DUET_VERSION="${PROJECT_VERSION}")

add_executable(duet app/main.cpp app/repl.cpp app/completion.cpp app/interrupt.cpp)
target_link_libraries(duet PRIVATE libduet PkgConfig::LIBEDIT)
target_compile_definitions(duet PRIVATE DUET_VERSION="${PROJECT_VERSION}")
set_target_properties(duet PROPERTIES BUILD_RPATH "$ORIGIN/../lib" INSTALL_RPATH "$ORIGIN/../lib")

# The build tree runs like an install: share/duet/{lua,media,scripts} point at the sources.
foreach(dir lua media scripts)
  file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/duet)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${PROJECT_BINARY_DIR}/share/duet/${dir} SYMBOLIC)
endforeach()

install(TARGETS libduet EXPORT duetTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS duet RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/duet model/include/duet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
