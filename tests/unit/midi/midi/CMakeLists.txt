duet_add_test(midi_tests
  SOURCES test_truth.cpp test_reader.cpp test_song.cpp test_writer.cpp test_corpus.cpp
  LIBS duet_midi_core
  NEEDS songs)
