// audio_song.cpp: the tracker's pipeline and the Song it fills.
#include "audio_song.h"

#include "audio_decode.h"
#include "beat_track.h"
#include "meter.h"
#include "onset.h"
#include "tempo.h"

#include <duet/error.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace duet {
namespace {

constexpr int audio_ppq = 480;

void check_range(const char* name, double value, double lo, double hi) {
    if (!(value >= lo && value <= hi))
        throw Error("audio options: " + std::string(name) + " = " + std::to_string(value) +
                    " (expected " + std::to_string(lo) + " to " + std::to_string(hi) + ")");
}

TempoChange tempo_change(long long tick, double time, double bpm) {
    TempoChange c;
    c.tick = tick;
    c.time = time;
    c.bpm = bpm;
    c.us_per_quarter = std::llround(60e6 / bpm);
    return c;
}

// Piecewise-constant tempo through the beats: each segment runs from beat j to beat k at the
// period (t_k - t_j) / (k - j), as long as it predicts every beat between within tolerance.
void fill_tempo_map(Song& song, double tolerance) {
    const auto& beats = song.beats;
    song.tempo_map.clear();
    size_t j = 0;
    while (j + 1 < beats.size()) {
        size_t k = j + 1;
        while (k + 1 < beats.size()) {
            size_t next = k + 1;
            double period = (beats[next].time - beats[j].time) / double(next - j);
            bool fits = true;
            for (size_t i = j + 1; i < next && fits; ++i)
                fits = std::abs(beats[j].time + period * double(i - j) - beats[i].time) <= tolerance;
            if (!fits) break;
            k = next;
        }
        double bpm = 60.0 * double(k - j) / (beats[k].time - beats[j].time);
        if (song.tempo_map.empty()) song.tempo_map.push_back(tempo_change(0, 0.0, bpm));
        else if (std::abs(song.tempo_map.back().bpm - bpm) > 1e-9)
            song.tempo_map.push_back(tempo_change(beats[j].tick, beats[j].time, bpm));
        j = k;
    }
}

// Beats, bars and beat numbers from the beat times and the meter guess.
void fill_grid(Song& song, const std::vector<double>& times, const audio::MeterGuess& meter) {
    const int m = meter.beats_per_bar;
    const double first_period = times.size() > 1 ? times[1] - times[0] : 60.0 / song.bpm();
    const long long first_tick = std::llround(times.front() / first_period * audio_ppq);
    // Beats before the downbeat form a short first bar, numbered as the end of a full bar.
    const int pickup = meter.downbeat_known ? meter.downbeat : 0;
    int bar = 0;
    for (size_t i = 0; i < times.size(); ++i) {
        Beat b;
        b.time = times[i];
        b.tick = first_tick + (long long)i * audio_ppq;
        int position = int((i + size_t(m) - size_t(pickup)) % size_t(m));  // 0 = downbeat
        if (i == 0 || position == 0) {
            ++bar;
            Bar record;
            record.time = b.time;
            record.number = bar;
            record.beats = 0;
            song.bars.push_back(record);
        }
        song.bars.back().beats += 1;
        b.bar = bar;
        b.beat = position + 1;
        song.beats.push_back(b);
    }
}

} // namespace

void AudioOptions::validate() const {
    check_range("min_bpm", min_bpm, 20, 600);
    check_range("max_bpm", max_bpm, 20, 600);
    if (max_bpm <= min_bpm)
        throw Error("audio options: max_bpm " + std::to_string(max_bpm) + " <= min_bpm " +
                    std::to_string(min_bpm) + " (expected min_bpm < max_bpm)");
    if (beats_per_bar != 0 && (beats_per_bar < 2 || beats_per_bar > 12))
        throw Error("audio options: beats_per_bar = " + std::to_string(beats_per_bar) +
                    " (expected 0 to detect, or 2 to 12)");
    check_range("tightness", tightness, 1, 10000);
    check_range("tempo_window_s", tempo_window_s, 2, 60);
    check_range("tempo_change_cost", tempo_change_cost, 0, 1000);
    check_range("tempo_map_tolerance_s", tempo_map_tolerance_s, 0.001, 0.2);
}

Song track_audio_song(const audio::DecodedAudio& decoded, const std::string& path,
                      const AudioOptions& options) {
    options.validate();
    if (!(decoded.sample_rate >= 8000 && decoded.sample_rate <= 384000))
        throw Error(path + ": sample rate " + std::to_string(decoded.sample_rate) + " Hz (expected 8000-384000)");
    Song song;
    song.path = path;
    song.source = "audio";
    song.format = 0;
    song.ppq = audio_ppq;
    song.tracks = 0;
    song.duration = decoded.duration();

    const audio::OnsetFeatures features = audio::compute_onsets(decoded.mono, decoded.sample_rate);
    audio::TempoPrior prior;
    prior.min_bpm = options.min_bpm;
    prior.max_bpm = options.max_bpm;
    audio::TempoTrackOptions tempo_options;
    tempo_options.window_s = options.tempo_window_s;
    tempo_options.change_per_octave = options.tempo_change_cost;
    tempo_options.follow_changes = options.follow_tempo;
    const audio::TempoEstimate tempo =
        audio::estimate_tempo(features.strength, features.frame_rate, prior, tempo_options);
    song.heard_bpm = audio::heard_tempo(features.strength, features.frame_rate);
    audio::BeatTrackOptions beat_options;
    beat_options.tightness = options.tightness;
    std::vector<double> frames = audio::track_beats(features.strength, tempo.period, beat_options);

    // Keep beats inside the audio and not before the music starts (level within 50 dB of peak).
    float peak = -120;
    for (float l : features.level_db) peak = std::max(peak, l);
    size_t music_start = 0;
    while (music_start < features.level_db.size() && features.level_db[music_start] < peak - 50) ++music_start;
    std::vector<double> kept, times;
    for (double f : frames) {
        double t = features.time_of(f);
        if (t < 0 || t > song.duration || f + 2 < double(music_start)) continue;
        kept.push_back(f);
        times.push_back(t);
    }

    audio::MeterGuess meter = audio::guess_meter(features, kept, options.beats_per_bar);
    Meter meter_entry;
    meter_entry.numerator = meter.beats_per_bar;
    meter_entry.denominator = 4;
    song.meters.push_back(meter_entry);
    song.downbeats_known = meter.downbeat_known;

    if (times.size() < 2) {
        // Nothing to follow (silence, a drone): a grid at the middle of the prior, and say so.
        double bpm = std::sqrt(options.min_bpm * options.max_bpm);
        song.warnings.push_back(path + ": no beats found in the audio; using a " +
                                std::to_string(int(std::lround(bpm))) + " bpm grid from time 0");
        times.clear();
        for (double t = 0; t < song.duration || times.size() < 2; t += 60.0 / bpm) times.push_back(t);
        meter.downbeat_known = false;
        song.downbeats_known = false;
    }
    fill_grid(song, times, meter);
    fill_tempo_map(song, options.tempo_map_tolerance_s);
    return song;
}

Song load_audio_song(const std::string& path, const AudioOptions& options) {
    options.validate();
    audio::DecodedAudio decoded = audio::decode_audio(path);
    return track_audio_song(decoded, path, options);
}

} // namespace duet
