// song_builder.cpp: from the reader's events to the song the dancers hear.
#include "song_builder.h"

#include "duet/error.h"

#include <algorithm>
#include <cmath>

namespace duet::midi {

namespace {

// Positions closer than this (in quarter notes) are the same place: guards the beat loops
// against rounding when a bar or beat length is not a binary fraction.
constexpr double kSame = 1e-9;

// A meta event of interest with its tick on the song's time line.
struct Timed {
    long long tick;
    const Event* event;
};

// Tempo, meter and section events of all tracks, in song order: by tick, then track, then
// position in the track (a stable sort of the tracks' events laid end to end).
std::vector<Timed> song_events(const MidiFile& file, std::vector<long long>& track_start) {
    std::vector<Timed> out;
    long long offset = 0;
    for (const Track& track : file.tracks) {
        track_start.push_back(offset);
        for (const Event& e : track.events) {
            if (e.status != 0xFF) continue;
            if (e.type == META_TEMPO || e.type == META_TIME_SIGNATURE || e.type == META_MARKER || e.type == META_CUE_POINT)
                out.push_back({offset + e.tick, &e});
        }
        if (file.format == 2) offset += track.end_tick;  // patterns play one after another
    }
    std::stable_sort(out.begin(), out.end(), [](const Timed& a, const Timed& b) { return a.tick < b.tick; });
    return out;
}

void build_tempo_map(const MidiFile& file, const std::vector<Timed>& events, Song& song) {
    std::vector<TempoChange> map(1);  // 120 bpm at tick 0 unless a tempo event says otherwise
    for (const Timed& t : events) {
        if (t.event->type != META_TEMPO) continue;
        if (t.tick != map.back().tick) map.push_back({});
        map.back().tick = t.tick;
        map.back().us_per_quarter = file.tempo_us(*t.event);  // the last one at a tick wins
    }
    // Keep changes only: a tempo equal to the one before it changes nothing.
    std::vector<TempoChange> changes;
    for (const TempoChange& c : map)
        if (changes.empty() || c.us_per_quarter != changes.back().us_per_quarter) changes.push_back(c);

    const double seconds_per_tick = file.ppq ? 0.0 : 1.0 / (song.smpte_fps * file.ticks_per_frame);
    for (size_t i = 0; i < changes.size(); ++i) {
        TempoChange& c = changes[i];
        c.bpm = 60e6 / double(c.us_per_quarter);
        if (i == 0) continue;
        const TempoChange& prev = changes[i - 1];
        if (file.ppq) {
            c.time = prev.time + double(c.tick - prev.tick) * double(prev.us_per_quarter) / (double(file.ppq) * 1e6);
            c.quarter = double(c.tick) / file.ppq;
        } else {  // SMPTE: ticks are a fixed length; the tempo only says where the quarters fall
            c.time = double(c.tick) * seconds_per_tick;
            c.quarter = prev.quarter + (c.time - prev.time) * 1e6 / double(prev.us_per_quarter);
        }
    }
    song.tempo_map = std::move(changes);
}

double tick_time(const MidiFile& file, const Song& song, long long tick) {
    if (!file.ppq) return double(tick) / (song.smpte_fps * file.ticks_per_frame);
    auto it = std::upper_bound(song.tempo_map.begin(), song.tempo_map.end(), tick,
                               [](long long t, const TempoChange& c) { return t < c.tick; });
    const TempoChange& c = *(it - 1);  // the map starts at tick 0
    return c.time + double(tick - c.tick) * double(c.us_per_quarter) / (double(file.ppq) * 1e6);
}

double tick_quarter(const MidiFile& file, const Song& song, long long tick) {
    if (file.ppq) return double(tick) / file.ppq;
    return song.quarter_at_time(tick_time(file, song, tick));
}

void build_meters(const MidiFile& file, const std::vector<Timed>& events, Song& song) {
    std::vector<Meter> meters(1);  // 4/4 at tick 0 unless a time signature says otherwise
    for (const Timed& t : events) {
        if (t.event->type != META_TIME_SIGNATURE) continue;
        std::string_view p = file.payload(*t.event);
        if (t.tick != meters.back().tick) meters.push_back({});
        meters.back().tick = t.tick;
        meters.back().numerator = (unsigned char)p[0];
        meters.back().denominator = 1 << (unsigned char)p[1];
    }
    std::vector<Meter> changes;
    for (const Meter& m : meters)
        if (changes.empty() || m.numerator != changes.back().numerator || m.denominator != changes.back().denominator)
            changes.push_back(m);
    for (Meter& m : changes) m.time = tick_time(file, song, m.tick);
    song.meters = std::move(changes);
}

double beat_quarters(const BeatUnit& unit, const Meter& m) {
    if (unit.kind == BeatUnit::Fixed) return unit.quarters;
    double note = 4.0 / m.denominator;
    bool compound = m.numerator > 3 && m.numerator % 3 == 0;
    return compound ? 3 * note : note;
}

void build_beats(const MidiFile& file, const SongOptions& options, double end_quarter, Song& song) {
    const double seconds_per_tick = file.ppq ? 0.0 : 1.0 / (song.smpte_fps * file.ticks_per_frame);
    // Count the beats first: a tiny file can declare an end millions of beats away, and the
    // limit must refuse it before the grid takes the memory.
    double beat_count = 0;
    for (size_t i = 0; i < song.meters.size(); ++i) {
        const double from = tick_quarter(file, song, song.meters[i].tick);
        const double to = i + 1 < song.meters.size() ? tick_quarter(file, song, song.meters[i + 1].tick) : end_quarter;
        beat_count += std::max(0.0, (to - from) / beat_quarters(options.beat, song.meters[i]));
    }
    if (beat_count > double(options.max_beats) + 1)
        throw Error(file.path + ": more than " + std::to_string(options.max_beats) +
                    " beats (the song is too long for the beat grid's limit)");
    int bar_number = 0;
    for (size_t i = 0; i < song.meters.size(); ++i) {
        const Meter& m = song.meters[i];
        const double from = tick_quarter(file, song, m.tick);
        const double to = i + 1 < song.meters.size() ? tick_quarter(file, song, song.meters[i + 1].tick) : end_quarter;
        const double bar_length = m.numerator * 4.0 / m.denominator;
        const double beat_length = beat_quarters(options.beat, m);
        for (double bar_start = from; bar_start < to - kSame; bar_start += bar_length) {
            const double bar_end = std::min(bar_start + bar_length, to);
            Bar bar;
            bar.number = ++bar_number;
            bar.time = song.time_at_quarter(bar_start);
            bar.beats = 0;
            for (int k = 0;; ++k) {
                double q = bar_start + k * beat_length;
                if (q >= bar_end - kSame) break;
                if (song.beats.size() >= options.max_beats)
                    throw Error(file.path + ": more than " + std::to_string(options.max_beats) +
                                " beats (the song is too long for the beat grid's limit)");
                Beat b;
                b.quarter = q;
                b.time = song.time_at_quarter(q);
                b.tick = file.ppq ? std::llround(q * file.ppq) : std::llround(b.time / seconds_per_tick);
                b.bar = bar.number;
                b.beat = ++bar.beats;
                song.beats.push_back(b);
            }
            song.bars.push_back(bar);
        }
    }
}

} // namespace

const std::vector<std::string>& beat_unit_names() {
    static const std::vector<std::string> names = {"quarter", "eighth", "half", "dotted-quarter", "dotted-eighth", "dotted-half", "meter"};
    return names;
}

BeatUnit beat_unit(std::string_view name) {
    static const double quarters[] = {1.0, 0.5, 2.0, 1.5, 0.75, 3.0};
    const auto& names = beat_unit_names();
    for (size_t i = 0; i + 1 < names.size(); ++i)
        if (name == names[i]) return {BeatUnit::Fixed, quarters[i]};
    if (name == "meter") return {BeatUnit::FollowMeter, 1.0};
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw Error("unknown beat unit '" + std::string(name) + "'" + did_you_mean(name, names) + " (expected one of: " + list + ")");
}

Song build_song(const MidiFile& file, const SongOptions& options) {
    Song song;
    song.path = file.path;
    song.source = "midi";
    song.format = file.format;
    song.ppq = file.ppq;
    song.smpte_fps = file.smpte_fps == 29 ? 30000.0 / 1001.0 : file.smpte_fps;
    song.smpte_ticks_per_frame = file.ticks_per_frame;
    song.tracks = int(file.tracks.size());
    song.warnings = file.warnings;

    std::vector<long long> track_start;
    std::vector<Timed> events = song_events(file, track_start);
    build_tempo_map(file, events, song);
    build_meters(file, events, song);

    long long end_tick = 0;
    for (size_t i = 0; i < file.tracks.size(); ++i) end_tick = std::max(end_tick, track_start[i] + file.tracks[i].end_tick);
    song.duration = tick_time(file, song, end_tick);
    build_beats(file, options, tick_quarter(file, song, end_tick), song);

    for (const Timed& t : events) {
        if (t.event->type != META_MARKER && t.event->type != META_CUE_POINT) continue;
        Section s;
        s.name = std::string(file.payload(*t.event));
        s.time = tick_time(file, song, t.tick);
        s.beat = song.beat_at(s.time);
        song.sections.push_back(std::move(s));
    }
    return song;
}

Song load_song(const std::string& path, const SongOptions& options) {
    return build_song(read_midi_file(path), options);
}

} // namespace duet::midi
