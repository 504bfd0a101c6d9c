// audio_file.cpp: FluidSynth's audio driver fed from a decoded audio file.
#include "audio_file.h"

#include "audio.h"

#include "duet/audio_file.h"
#include "duet/error.h"

#include <fluidsynth.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace duet::viewer {

struct AudioFilePlayer::Impl {
    AudioFile audio;  // read-only once the driver runs
    fluid_settings_t* settings = nullptr;
    fluid_audio_driver_t* driver = nullptr;
    std::string status;
    // Shared with the audio thread. The position is in frames, fractional at speeds other than 1.
    std::atomic<bool> playing{false};
    std::atomic<double> position{0};
    std::atomic<double> speed{1};

    ~Impl() {
        if (driver) delete_fluid_audio_driver(driver);  // stops the callbacks before anything else goes
        if (settings) delete_fluid_settings(settings);
    }

    // FluidSynth's audio thread: `len` frames into `nout` zeroed channel buffers.
    static int render(void* data, int len, int, float*[], int nout, float* out[]) {
        Impl& p = *static_cast<Impl*>(data);
        if (!p.playing.load()) return FLUID_OK;  // paused: the buffers are already silence
        double start = p.position.load();
        double rate = p.speed.load();
        if (std::abs(rate - 1.0) < 1e-9) {
            const long long frames = p.audio.frames();
            const int channels = p.audio.channels;
            const long long first = (long long)(std::llround(start));
            for (int i = 0; i < len; ++i) {
                long long frame = first + i;
                if (frame < 0 || frame >= frames) continue;  // past the end: silence
                const float* in = &p.audio.samples[size_t(frame * channels)];
                for (int c = 0; c < nout; ++c) out[c][i] = in[std::min(c, channels - 1)];
            }
        }
        // A seek from the window between the load and here wins: only advance our own position.
        p.position.compare_exchange_strong(start, start + len * rate);
        return FLUID_OK;
    }
};

AudioFilePlayer::AudioFilePlayer(const std::string& path) : impl_(std::make_unique<Impl>()) {
    Impl& p = *impl_;
    try {
        p.audio = read_audio_file(path);
        quiet_fluidsynth();  // this player reports failure in status() instead
        p.settings = new_fluid_settings();
        if (!p.settings) throw Error("viewer: cannot create FluidSynth settings");
        if (fluid_settings_setnum(p.settings, "synth.sample-rate", double(p.audio.rate)) != FLUID_OK)
            throw Error(path + ": FluidSynth cannot play at " + std::to_string(p.audio.rate) + " Hz");
        p.driver = new_fluid_audio_driver2(p.settings, &Impl::render, &p);
        if (!p.driver) p.status = "no audio device: the viewer runs silent";
        else p.status = "playing " + path;
    } catch (const Error& e) {
        p.status = std::string(e.what()) + ": the viewer runs silent";
    }
}

AudioFilePlayer::~AudioFilePlayer() = default;

bool AudioFilePlayer::audible() const { return impl_->driver != nullptr; }
const std::string& AudioFilePlayer::status() const { return impl_->status; }

void AudioFilePlayer::play_from(double seconds, double speed) {
    Impl& p = *impl_;
    if (!p.driver) return;
    p.speed.store(speed);
    p.position.store(std::max(0.0, seconds) * p.audio.rate);
    p.playing.store(true);
}

void AudioFilePlayer::pause() { impl_->playing.store(false); }

double AudioFilePlayer::seconds() const {
    const Impl& p = *impl_;
    return p.audio.rate > 0 ? p.position.load() / p.audio.rate : 0.0;
}

} // namespace duet::viewer
