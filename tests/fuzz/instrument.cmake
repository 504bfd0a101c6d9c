# instrument.cmake: compiles every target of the project with sanitizers and libFuzzer's
# coverage hooks when DUET_FUZZ is ON, so the fuzzers see the readers' branches (the core
# libraries and libduet, not just the entry files) and ASan/UBSan watch all of it.
#
# Included from tests/fuzz/CMakeLists.txt. It works from this folder by walking the targets of
# every directory once the whole project is configured (cmake_language(DEFER)), so nothing
# outside tests/fuzz needs to know about fuzzing. Each target gets, PRIVATE:
#   compile: -fsanitize=fuzzer-no-link,address,undefined  (coverage without libFuzzer's main)
#   link:    -fsanitize=address,undefined                 (executables, shared libraries, modules)
# Plug-in modules are linked with -z defs; clang leaves the sanitizer runtime out of shared
# objects (the executable that loads them carries it), so the modules get -z undefs after it.
include_guard(GLOBAL)

# The buildsystem targets of `dir` and of every folder below it, into `out`.
function(duet_fuzz_collect_targets dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub ${subdirs})
    duet_fuzz_collect_targets(${sub} sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

# Runs deferred in the top-level folder's scope, so the flags are spelled out here.
function(duet_fuzz_instrument_all)
  set(compile_flags -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
      -fno-sanitize-recover=undefined -fno-sanitize=vptr
      -Wno-unknown-warning-option)  # the top level passes gcc-only -Wshadow=local
  set(link_flags -fsanitize=address,undefined)
  duet_fuzz_collect_targets(${PROJECT_SOURCE_DIR} targets)
  foreach(t ${targets})
    get_target_property(type ${t} TYPE)
    if(NOT type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY)$")
      continue()
    endif()
    target_compile_options(${t} PRIVATE ${compile_flags})
    if(type MATCHES "^(EXECUTABLE|SHARED_LIBRARY|MODULE_LIBRARY)$")
      target_link_options(${t} PRIVATE ${link_flags})
    endif()
    if(type STREQUAL "MODULE_LIBRARY")
      target_link_options(${t} PRIVATE -Wl,-z,undefs)
    endif()
  endforeach()
endfunction()

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DUET_FUZZ needs clang (libFuzzer): configure with `cmake --preset fuzz`")
endif()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL duet_fuzz_instrument_all)
