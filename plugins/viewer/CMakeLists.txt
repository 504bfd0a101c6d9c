# The viewer plug-in: window (GLFW + Dear ImGui), headless frames and video (EGL or a hidden
# GLFW window, ffmpeg), the song's audio (FluidSynth; audio files decoded by duet/audio_file.h) and the danceplan chart (SVG, PNG).
pkg_check_modules(VIEWER_DEPS REQUIRED IMPORTED_TARGET glfw3 opengl egl libpng)
# FluidSynth: its headers only. The library is opened on the first sound (fluidsynth_loader.cpp),
# since loading it and its ~70 dependencies took most of duet's start-up.
pkg_check_modules(FLUIDSYNTH REQUIRED fluidsynth)
# Debian's libimgui-dev: a static, position-independent libimgui.a holding the core and the
# backends (imgui_impl_glfw, imgui_impl_opengl3); its imgui.pc requires stb (libstb-dev).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# Debian's libtinygltf-dev: the glTF 2.0 model and its .glb writer (gltf_export.cpp), a shared
# library built with its JSON library (nlohmann-json3-dev, whose header tiny_gltf.h includes).
find_package(TinyGLTF REQUIRED)
add_library(duet_viewer_core STATIC
  audio.cpp audio_file.cpp quiet_drivers.cpp camera.cpp chart.cpp chart_overview.cpp label_spots.cpp context.cpp couple.cpp encoder.cpp frame_sink.cpp font.cpp footprints.cpp
  gltf_export.cpp image.cpp mannequin.cpp drawing.cpp render.cpp renderer.cpp scene.cpp window.cpp yuv.cpp panel.cpp fluidsynth_loader.cpp)
target_link_libraries(duet_viewer_core PUBLIC libduet PkgConfig::VIEWER_DEPS PkgConfig::IMGUI duet_audio_file)
target_link_libraries(duet_viewer_core PUBLIC ${CMAKE_DL_LIBS})
target_link_libraries(duet_viewer_core PRIVATE TinyGLTF::TinyGLTF)
target_include_directories(duet_viewer_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${FLUIDSYNTH_INCLUDE_DIRS})

duet_add_plugin(viewer SOURCES plugin.cpp wrap_viewer.cpp LIBS duet_viewer_core)
# The per-pixel loops of a video frame's colour conversion: -O3 vectorizes them (bench_viewer's
# yuv420p: about 3x faster than at -O2).
set_source_files_properties(yuv.cpp PROPERTIES COMPILE_OPTIONS -O3)
