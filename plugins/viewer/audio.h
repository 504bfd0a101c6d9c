// audio.h: the song as sound — rendered to a WAV file for the video, or played live in the window.
// FluidSynth with a General MIDI soundfont (Debian's fluid-soundfont-gm by default).
#pragma once

#include <memory>
#include <string>

namespace duet::viewer {

// The soundfont to use: $DUET_SOUNDFONT, else /usr/share/sounds/sf2/FluidR3_GM.sf2; "" if neither exists.
std::string default_soundfont();

// Turns FluidSynth's own logging and its audio drivers' messages off (once; both stay on under
// DUET_LOG=debug): they print to stderr, and the viewer reports failures itself, in one line.
void quiet_fluidsynth();
// True under DUET_LOG=debug, when the drivers may speak.
bool audio_debug();
// Silences libasound's error messages (quiet_drivers.cpp); call once libfluidsynth is loaded.
void quiet_audio_drivers();

// Renders a MIDI file to a 44.1 kHz float WAV at `wav_path` (written in place: callers pass a
// temporary name). Throws duet::Error naming the file that failed.
void render_midi_to_wav(const std::string& midi_path, const std::string& soundfont, const std::string& wav_path);

// Live playback of a MIDI file. Without an audio device it stays silent and says why once.
class MidiPlayer {
public:
    MidiPlayer(const std::string& midi_path, const std::string& soundfont, int ppq);
    ~MidiPlayer();
    MidiPlayer(const MidiPlayer&) = delete;
    MidiPlayer& operator=(const MidiPlayer&) = delete;

    bool audible() const;                 // an audio device is playing
    const std::string& status() const;    // why it is silent, or what it plays
    void play_from(double quarter, double speed);  // starts at a position in quarter notes
    void pause();
    double quarter() const;               // where the player is, in quarter notes

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace duet::viewer
