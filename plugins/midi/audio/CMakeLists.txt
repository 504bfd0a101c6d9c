# duet_audio_core: songs from audio files (libsndfile decoding, our own beat tracker).
# Added by the midi plug-in (add_subdirectory(audio)), which links it and dispatches
# midi.load("x.wav" / ".flac" / ".ogg" / ".mp3") to duet::load_audio_song.

add_library(duet_audio_core STATIC
  audio_decode.cpp
  audio_song.cpp
  beat_track.cpp
  fft.cpp
  meter.cpp
  onset.cpp
  tempo.cpp)
target_link_libraries(duet_audio_core PUBLIC libduet duet_audio_file)
target_include_directories(duet_audio_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
