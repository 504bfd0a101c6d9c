# viewer_tests: the Lua-free domain code (footprints, scene, chart, PNG, ffmpeg arguments, audio
# files, the glTF export, read back with tinygltf's loader).
find_package(TinyGLTF REQUIRED)
duet_add_test(viewer_tests
  SOURCES test_footprints.cpp test_scene.cpp test_image.cpp test_audio_file.cpp test_gltf.cpp test_label_spots.cpp
  LIBS duet_viewer_core TinyGLTF::TinyGLTF)

# viewer_gl_tests: rendering checked by pixels, frames and video, under Xvfb (xvfb-run -a) so
# that both the EGL and the hidden-GLFW contexts are exercised. Skips (77) without a context.
add_executable(viewer_gl_tests test_render.cpp test_video.cpp)
target_link_libraries(viewer_gl_tests PRIVATE duet_doctest_main duet_viewer_core)
set_target_properties(viewer_gl_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
# The video case also needs ffmpeg and a soundfont (the suite needs_ffmpeg), the EGL/GLFW case
# both kinds of context (needs_egl_glfw): each its own test
# (tests/unit/test_support.h).
add_test(NAME viewer_gl_tests
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_headless.sh $<TARGET_FILE:viewer_gl_tests> --test-suite-exclude=needs_*
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME viewer_gl_tests.needs_ffmpeg
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_headless.sh $<TARGET_FILE:viewer_gl_tests> --test-suite=needs_ffmpeg
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME viewer_gl_tests.needs_egl_glfw
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_headless.sh $<TARGET_FILE:viewer_gl_tests> --test-suite=needs_egl_glfw
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(viewer_gl_tests viewer_gl_tests.needs_ffmpeg viewer_gl_tests.needs_egl_glfw PROPERTIES
  ENVIRONMENT "${DUET_TEST_ENV}" SKIP_RETURN_CODE 77 TIMEOUT 600)
