// midi_writer.cpp: events in, Standard MIDI File bytes out.
#include "midi_writer.h"

#include "duet/error.h"
#include "duet/files.h"

#include <algorithm>
#include <cmath>

namespace duet::midi {

namespace {

constexpr long long kMaxTick = 0x0FFFFFFF;  // the largest delta a 4-byte number holds
constexpr int kMaxTracks = 1024;

[[noreturn]] void fail(const std::string& message) { throw Error("midi writer: " + message); }

void check_range(const char* what, long long value, long long lo, long long hi) {
    if (value < lo || value > hi)
        fail(std::string(what) + " " + std::to_string(value) + " (expected " + std::to_string(lo) + " to " + std::to_string(hi) + ")");
}

void put_number(std::string& out, uint32_t value) {
    char buf[4];
    int n = 0;
    buf[n++] = char(value & 0x7F);
    while (value >>= 7) buf[n++] = char(0x80 | (value & 0x7F));
    while (n) out += buf[--n];
}

void put_be(std::string& out, uint32_t value, int bytes) {
    for (int i = bytes - 1; i >= 0; --i) out += char((value >> (8 * i)) & 0xFF);
}

} // namespace

MidiWriter::MidiWriter(int ppq, int format) : format_(format) {
    check_range("ppq", ppq, 1, 32767);
    check_range("format", format, 0, 2);
    division_ = uint16_t(ppq);
}

MidiWriter MidiWriter::smpte(int fps, int ticks_per_frame, int format) {
    if (fps != 24 && fps != 25 && fps != 29 && fps != 30) fail("SMPTE frames per second " + std::to_string(fps) + " (expected 24, 25, 29 or 30)");
    check_range("SMPTE ticks per frame", ticks_per_frame, 1, 255);
    MidiWriter w(1, format);
    w.division_ = uint16_t(uint16_t(uint8_t(int8_t(-fps))) << 8 | ticks_per_frame);
    return w;
}

MidiWriter::TrackData& MidiWriter::track(int index) {
    check_range("track", index, 0, format_ == 0 ? 0 : kMaxTracks - 1);
    if (size_t(index) >= tracks_.size()) tracks_.resize(size_t(index) + 1);
    return tracks_[size_t(index)];
}

void MidiWriter::add(int track_index, WrittenEvent e, int group) {
    check_range("tick", e.tick, 0, kMaxTick);
    track(track_index).events.push_back({std::move(e), group, added_++});
}

void MidiWriter::meta(int track_index, long long tick, uint8_t type, std::string payload) {
    if (payload.size() > size_t(kMaxTick)) fail("meta event of " + std::to_string(payload.size()) + " bytes (expected at most 268435455)");
    WrittenEvent e;
    e.tick = tick;
    e.status = 0xFF;
    e.type = type;
    e.payload = std::move(payload);
    add(track_index, std::move(e), 0);
}

void MidiWriter::tempo(long long tick, double bpm, int track_index) {
    if (!(bpm > 0) || !std::isfinite(bpm)) fail("tempo of " + std::to_string(bpm) + " bpm (expected a positive number)");
    tempo_us(tick, std::llround(60e6 / bpm), track_index);
}

void MidiWriter::tempo_us(long long tick, long long us, int track_index) {
    check_range("tempo in microseconds per quarter note", us, 1, 0xFFFFFF);
    std::string p;
    put_be(p, uint32_t(us), 3);
    meta(track_index, tick, 0x51, p);
}

void MidiWriter::meter(long long tick, int numerator, int denominator, int track_index) {
    check_range("meter numerator", numerator, 1, 255);
    int log2 = 0;
    while (log2 <= 6 && (1 << log2) != denominator) ++log2;
    if (log2 > 6) fail("meter denominator " + std::to_string(denominator) + " (expected 1, 2, 4, 8, 16, 32 or 64)");
    // 24 MIDI clocks per quarter note, 8 thirty-seconds per quarter: the usual values.
    std::string p{char(numerator), char(log2), char(96 / denominator ? 96 / denominator : 1), char(8)};
    meta(track_index, tick, 0x58, p);
}

void MidiWriter::marker(long long tick, const std::string& name, int track_index) { meta(track_index, tick, 0x06, name); }
void MidiWriter::cue_point(long long tick, const std::string& name, int track_index) { meta(track_index, tick, 0x07, name); }
void MidiWriter::track_name(int track_index, const std::string& name) { meta(track_index, 0, 0x03, name); }

void MidiWriter::note(int track_index, int channel, long long tick, long long duration, int key, int velocity) {
    check_range("channel", channel, 0, 15);
    check_range("key", key, 0, 127);
    check_range("velocity", velocity, 1, 127);
    check_range("duration", duration, 0, kMaxTick);
    WrittenEvent on;
    on.tick = tick;
    on.status = uint8_t(0x90 | channel);
    on.data1 = uint8_t(key);
    on.data2 = uint8_t(velocity);
    WrittenEvent off = on;
    off.tick = tick + duration;
    off.data2 = 0;
    check_range("note end tick", off.tick, 0, kMaxTick);
    add(track_index, on, 2);
    add(track_index, off, 1);
}

void MidiWriter::program(int track_index, int channel, long long tick, int program_number) {
    check_range("channel", channel, 0, 15);
    check_range("program", program_number, 0, 127);
    WrittenEvent e;
    e.tick = tick;
    e.status = uint8_t(0xC0 | channel);
    e.data1 = uint8_t(program_number);
    add(track_index, e, 2);
}

void MidiWriter::control(int track_index, int channel, long long tick, int controller, int value) {
    check_range("channel", channel, 0, 15);
    check_range("controller", controller, 0, 127);
    check_range("controller value", value, 0, 127);
    WrittenEvent e;
    e.tick = tick;
    e.status = uint8_t(0xB0 | channel);
    e.data1 = uint8_t(controller);
    e.data2 = uint8_t(value);
    add(track_index, e, 2);
}

void MidiWriter::end_at(int track_index, long long tick) {
    check_range("tick", tick, 0, kMaxTick);
    TrackData& t = track(track_index);
    t.end = std::max(t.end, tick);
}

std::vector<WrittenEvent> MidiWriter::events(int track_index) const {
    check_range("track", track_index, 0, std::max(0, int(tracks_.size()) - 1));
    std::vector<WrittenEvent> out;
    long long end = 0;
    if (size_t(track_index) < tracks_.size()) {
        const TrackData& t = tracks_[size_t(track_index)];
        std::vector<const Pending*> order;
        order.reserve(t.events.size());
        for (const Pending& p : t.events) order.push_back(&p);
        std::sort(order.begin(), order.end(), [](const Pending* a, const Pending* b) {
            if (a->event.tick != b->event.tick) return a->event.tick < b->event.tick;
            if (a->group != b->group) return a->group < b->group;
            return a->order < b->order;
        });
        out.reserve(order.size() + 1);
        for (const Pending* p : order) out.push_back(p->event);
        end = std::max(t.end, out.empty() ? 0 : out.back().tick);
    }
    WrittenEvent eot;
    eot.tick = end;
    eot.status = 0xFF;
    eot.type = 0x2F;
    out.push_back(eot);
    return out;
}

std::string MidiWriter::bytes() const {
    const int count = std::max(1, int(tracks_.size()));
    std::string out = "MThd";
    put_be(out, 6, 4);
    put_be(out, uint32_t(format_), 2);
    put_be(out, uint32_t(count), 2);
    put_be(out, division_, 2);
    std::string body;
    for (int t = 0; t < count; ++t) {
        body.clear();
        long long tick = 0;
        uint8_t running = 0;
        for (const WrittenEvent& e : events(t)) {
            put_number(body, uint32_t(e.tick - tick));
            tick = e.tick;
            if (e.status == 0xFF) {
                running = 0;  // meta events cancel running status
                body += char(0xFF);
                body += char(e.type);
                put_number(body, uint32_t(e.payload.size()));
                body += e.payload;
                continue;
            }
            if (e.status != running) body += char(e.status);
            running = e.status;
            body += char(e.data1);
            uint8_t kind = e.status & 0xF0;
            if (kind != 0xC0 && kind != 0xD0) body += char(e.data2);
        }
        out += "MTrk";
        put_be(out, uint32_t(body.size()), 4);
        out += body;
    }
    return out;
}

void MidiWriter::save(const std::string& path) const { write_file_atomic(path, bytes()); }

} // namespace duet::midi
