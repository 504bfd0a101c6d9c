// audio.cpp: FluidSynth's file renderer and audio driver.
#include "audio.h"

#include "duet/error.h"

#include <fluidsynth.h>

#include <cstdlib>
#include <filesystem>

namespace duet::viewer {

std::string default_soundfont() {
    if (const char* env = std::getenv("DUET_SOUNDFONT"); env && *env && std::filesystem::exists(env)) return env;
    const char* debian = "/usr/share/sounds/sf2/FluidR3_GM.sf2";
    return std::filesystem::exists(debian) ? debian : "";
}

void quiet_fluidsynth() {
    static bool done = false;
    if (done) return;
    done = true;
    if (audio_debug()) return;
    for (int level : {FLUID_PANIC, FLUID_ERR, FLUID_WARN, FLUID_INFO, FLUID_DBG}) fluid_set_log_function(level, nullptr, nullptr);
    quiet_audio_drivers();  // after the first FluidSynth call, which loaded libfluidsynth and its libasound
}

namespace {

struct Synth {
    fluid_settings_t* settings = nullptr;
    fluid_synth_t* synth = nullptr;
    fluid_player_t* player = nullptr;
    ~Synth() {
        if (player) delete_fluid_player(player);
        if (synth) delete_fluid_synth(synth);
        if (settings) delete_fluid_settings(settings);
    }
    // Creates the synth and the player for a MIDI file; the caller sets driver settings first.
    void open(const std::string& midi, const std::string& soundfont) {
        synth = new_fluid_synth(settings);
        if (!synth) throw Error("viewer: cannot create a FluidSynth synthesizer");
        if (soundfont.empty()) throw Error("viewer: no soundfont (install fluid-soundfont-gm or set DUET_SOUNDFONT)");
        if (fluid_synth_sfload(synth, soundfont.c_str(), 1) == FLUID_FAILED)
            throw Error(soundfont + ": cannot load the soundfont");
        player = new_fluid_player(synth);
        if (!player || fluid_player_add(player, midi.c_str()) != FLUID_OK)
            throw Error(midi + ": FluidSynth cannot read the MIDI file");
    }
};

} // namespace

void render_midi_to_wav(const std::string& midi, const std::string& soundfont, const std::string& wav) {
    quiet_fluidsynth();
    Synth s;
    s.settings = new_fluid_settings();
    fluid_settings_setstr(s.settings, "audio.file.name", wav.c_str());
    fluid_settings_setstr(s.settings, "audio.file.type", "wav");
    // Float samples: no dither noise, so the same song always renders to the same bytes.
    fluid_settings_setstr(s.settings, "audio.file.format", "float");
    fluid_settings_setnum(s.settings, "synth.sample-rate", 44100.0);
    fluid_settings_setint(s.settings, "player.timing-source", 0);  // sample clock, not the system timer
    fluid_settings_setint(s.settings, "synth.lock-memory", 0);
    fluid_settings_setint(s.settings, "synth.cpu-cores", 1);
    s.open(midi, soundfont);
    fluid_file_renderer_t* renderer = new_fluid_file_renderer(s.synth);
    if (!renderer) throw Error(wav + ": FluidSynth cannot write the audio file");
    fluid_player_play(s.player);
    while (fluid_player_get_status(s.player) == FLUID_PLAYER_PLAYING)
        if (fluid_file_renderer_process_block(renderer) != FLUID_OK) break;
    delete_fluid_file_renderer(renderer);
}

struct MidiPlayer::Impl {
    Synth s;
    fluid_audio_driver_t* driver = nullptr;
    std::string midi, soundfont, status;
    int ppq = 480;
    bool playing = false;
    ~Impl() {
        if (driver) delete_fluid_audio_driver(driver);
    }
};

MidiPlayer::MidiPlayer(const std::string& midi, const std::string& soundfont, int ppq) : impl_(std::make_unique<Impl>()) {
    quiet_fluidsynth();
    Impl& p = *impl_;
    p.midi = midi;
    p.soundfont = soundfont;
    p.ppq = ppq > 0 ? ppq : 480;
    try {
        p.s.settings = new_fluid_settings();
        fluid_settings_setint(p.s.settings, "synth.lock-memory", 0);
        p.s.open(midi, soundfont);
        p.driver = new_fluid_audio_driver(p.s.settings, p.s.synth);
        if (!p.driver) p.status = "no audio device: the viewer runs silent";
        else p.status = "playing " + midi + " with " + soundfont;
    } catch (const Error& e) {
        p.status = std::string(e.what()) + ": the viewer runs silent";
    }
}

MidiPlayer::~MidiPlayer() = default;

bool MidiPlayer::audible() const { return impl_->driver != nullptr; }
const std::string& MidiPlayer::status() const { return impl_->status; }

void MidiPlayer::play_from(double quarter, double speed) {
    Impl& p = *impl_;
    if (!p.driver) return;
    fluid_player_set_tempo(p.s.player, FLUID_PLAYER_TEMPO_INTERNAL, speed);
    fluid_player_seek(p.s.player, int(quarter * p.ppq));
    if (!p.playing) fluid_player_play(p.s.player);
    p.playing = true;
}

void MidiPlayer::pause() {
    Impl& p = *impl_;
    if (!p.driver || !p.playing) return;
    fluid_player_stop(p.s.player);
    fluid_synth_all_notes_off(p.s.synth, -1);
    p.playing = false;
}

double MidiPlayer::quarter() const {
    const Impl& p = *impl_;
    if (!p.s.player) return 0;
    return double(fluid_player_get_current_tick(p.s.player)) / p.ppq;
}

} // namespace duet::viewer
