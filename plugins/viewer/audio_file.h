// audio_file.h: a song that came from an audio file (WAV, FLAC, OGG, MP3), decoded by the
// model's one decoder (duet/audio_file.h) and played live in the window through FluidSynth's
// audio driver.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace duet::viewer {


// Live playback of an audio file, with MidiPlayer's interface in seconds. Without an audio
// device (or when the file cannot be decoded) it stays silent and says why in status().
class AudioFilePlayer {
public:
    explicit AudioFilePlayer(const std::string& path);
    ~AudioFilePlayer();
    AudioFilePlayer(const AudioFilePlayer&) = delete;
    AudioFilePlayer& operator=(const AudioFilePlayer&) = delete;

    bool audible() const;                 // an audio device is playing
    const std::string& status() const;    // why it is silent, or what it plays
    // Starts at a position in seconds. At a speed other than 1 the clock runs at that speed
    // but the output is silent: we do not resample.
    void play_from(double seconds, double speed);
    void pause();
    double seconds() const;               // where the player is (past the end: silence, still counting)

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace duet::viewer
