# Fixture plug-ins for the loader tests: one good, one per failure the loader reports.
# fixtures/   the good one and the broken ones, all in one folder
# dup/        a second plug-in with the good one's id, searched after fixtures/
set(DUET_FIXTURE_DIR ${PROJECT_BINARY_DIR}/tests/plugin-fixtures)
function(duet_fixture_plugin name define dir)
  add_library(fixture_${name} MODULE fixture.cpp)
  target_link_libraries(fixture_${name} PRIVATE libduet)
  target_compile_definitions(fixture_${name} PRIVATE ${define}=1 FIXTURE_NAME=${name})
  set_target_properties(fixture_${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY ${DUET_FIXTURE_DIR}/${dir} CXX_VISIBILITY_PRESET hidden
    BUILD_RPATH "$<TARGET_FILE_DIR:libduet>")
  add_dependencies(duet_fixture_plugins fixture_${name})
endfunction()
add_custom_target(duet_fixture_plugins ALL)
duet_fixture_plugin(good FIXTURE_GOOD fixtures)
duet_fixture_plugin(no_entry FIXTURE_NO_ENTRY fixtures)
duet_fixture_plugin(abi_major FIXTURE_ABI_MAJOR fixtures)
duet_fixture_plugin(abi_minor FIXTURE_ABI_MINOR fixtures)
duet_fixture_plugin(struct_size FIXTURE_STRUCT_SIZE fixtures)
duet_fixture_plugin(init_fails FIXTURE_INIT_FAILS fixtures)
duet_fixture_plugin(duplicate FIXTURE_DUPLICATE dup)
# A file that is not a shared library at all.
file(WRITE ${DUET_FIXTURE_DIR}/fixtures/not_a_library.so "this is not an ELF file\n")
set(DUET_FIXTURE_DIR ${DUET_FIXTURE_DIR} PARENT_SCOPE)
