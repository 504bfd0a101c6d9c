// midi_bytes.h: building MIDI files byte by byte in tests, so that each test shows the exact
// bytes it feeds the reader.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>

namespace duet::test {

inline std::string bytes(std::initializer_list<int> list) {
    std::string s;
    for (int b : list) s += char(b & 0xFF);
    return s;
}

inline std::string be(uint32_t v, int n) {
    std::string s;
    for (int i = n - 1; i >= 0; --i) s += char(i < 4 ? (v >> (8 * i)) & 0xFF : 0);  // leading zeros past 4 bytes
    return s;
}

inline std::string chunk(const std::string& id, const std::string& body) { return id + be(uint32_t(body.size()), 4) + body; }

inline std::string header(int format, int tracks, int division) {
    return chunk("MThd", be(uint32_t(format), 2) + be(uint32_t(tracks), 2) + be(uint32_t(division), 2));
}

// A tempo meta event with delta 0.
inline std::string tempo_event(uint32_t us) { return bytes({0x00, 0xFF, 0x51, 0x03}) + be(us, 3); }
inline std::string end_of_track(int delta = 0) { return bytes({delta, 0xFF, 0x2F, 0x00}); }

} // namespace duet::test
