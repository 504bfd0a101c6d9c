# libduet: the plug-in loader, the service registry, the Lua host and the shared vocabulary
# types. Every .cpp in core/ belongs to it (a new vocabulary type is a header in include/duet
# and a file here).
file(GLOB DUET_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_library(libduet SHARED ${DUET_CORE_SOURCES})
add_library(duet::libduet ALIAS libduet)
set_target_properties(libduet PROPERTIES OUTPUT_NAME duet VERSION ${PROJECT_VERSION} SOVERSION 0
  EXPORT_NAME libduet)
target_include_directories(libduet PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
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
install(DIRECTORY include/duet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
