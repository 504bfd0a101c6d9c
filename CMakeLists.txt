cmake_minimum_required(VERSION 3.25)
project(duet VERSION 0.1.0 LANGUAGES C CXX)

# duet: two characters dancing together, to the music, on footsteps a person can read.
# The host (libduet + the duet executable) and its plug-ins; see README.md and docs/architecture.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(DUET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DUET_TESTS "Build the tests" ON)
option(DUET_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)
option(DUET_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

# Plug-ins live in <prefix>/lib/duet/plugins, found from the executable as ../lib/duet/plugins.
set(CMAKE_INSTALL_LIBDIR lib)
include(GNUInstallDirs)
# Build tree laid out like the install tree, so that it runs the same way.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(DUET_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib/duet/plugins)

add_compile_options(-Wall -Wextra -Wpedantic -Wno-unused-parameter)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wshadow=local)
endif()
if(DUET_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)

include(cmake/duet_plugin.cmake)

add_subdirectory(host)
add_subdirectory(plugins)

if(DUET_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Install: duet, libduet, the plug-ins, the SDK headers, lua/, media/, and the CMake package.
foreach(dir lua media scripts)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir})
    install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/duet/${dir})
  endif()
endforeach()
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/duetConfig.cmake.in
  ${PROJECT_BINARY_DIR}/duetConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/duet)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/duetConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/duetConfig.cmake ${PROJECT_BINARY_DIR}/duetConfigVersion.cmake
  cmake/duet_plugin.cmake cmake/plugin.map
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/duet)
install(EXPORT duetTargets NAMESPACE duet:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/duet)
