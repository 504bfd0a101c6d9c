duet_add_test(host_tests SOURCES test_loader.cpp test_luax.cpp test_files.cpp test_errors.cpp test_random.cpp)
target_compile_definitions(host_tests PRIVATE DUET_FIXTURE_DIR="${DUET_FIXTURE_DIR}")
add_dependencies(host_tests duet_fixture_plugins)

# The REPL through a pseudo-terminal, and the command line, against the real binary.
duet_add_test(app_tests SOURCES test_repl.cpp test_command_line.cpp NEEDS gl)
target_link_libraries(app_tests PRIVATE util)
target_compile_definitions(app_tests PRIVATE DUET_FIXTURE_DIR="${DUET_FIXTURE_DIR}")
add_dependencies(app_tests duet duet_fixture_plugins)
