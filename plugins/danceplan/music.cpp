// music.cpp: reading a dance's Tempo, Meter and Count.
#include "music.h"

#include "xml_util.h"

#include <string_view>

namespace duet::danceplan {

namespace {

// Slowest and fastest counted beat a dance may declare (the audio tracker's own limits).
constexpr double kMinBpm = 20, kMaxBpm = 600;

// The names Count accepts: the midi plug-in's beat units (plugins/midi/README.md), so the value
// passes straight to midi.load's `beat` option.
const std::initializer_list<const char*> kCounts = {"quarter", "eighth", "half", "dotted-quarter", "dotted-eighth", "dotted-half"};

bool read_bpm(std::string_view s, double& out) { return parse_number(s, out) && out >= kMinBpm && out <= kMaxBpm; }

void read_tempo(const XmlFile& f, const tinyxml2::XMLElement& e, DanceMusic& m) {
    const std::string text = *f.text(e, "Tempo");
    const std::string expected = " (expected \"MIN-MAX\" in beats per minute, " + format_number(kMinBpm) + " to " +
                                 format_number(kMaxBpm) + ", MIN below MAX, e.g. Tempo=\"150-220\")";
    const size_t dash = text.find('-', 1);
    double lo = 0, hi = 0;
    if (dash == std::string::npos || !read_bpm(std::string_view(text).substr(0, dash), lo) ||
        !read_bpm(std::string_view(text).substr(dash + 1), hi))
        f.fail(e, "Tempo=\"" + text + "\" is not a tempo range" + expected);
    if (!(lo < hi)) f.fail(e, "Tempo=\"" + text + "\" runs backwards or is empty" + expected);
    m.min_bpm = lo;
    m.max_bpm = hi;
}

void read_meter(const XmlFile& f, const tinyxml2::XMLElement& e, DanceMusic& m) {
    const std::string text = *f.text(e, "Meter");
    const size_t slash = text.find('/');
    long long n = 0, d = 0;
    const bool parsed = slash != std::string::npos && parse_integer(std::string_view(text).substr(0, slash), n) &&
                        parse_integer(std::string_view(text).substr(slash + 1), d);
    if (!parsed || n < 1 || n > 16 || !(d == 1 || d == 2 || d == 4 || d == 8 || d == 16))
        f.fail(e, "Meter=\"" + text + "\" is not a meter (expected \"BEATS/NOTE\": 1 to 16 beats a bar, a note of 1, 2, 4, 8 or 16, e.g. Meter=\"4/4\" or \"3/4\")");
    m.numerator = int(n);
    m.denominator = int(d);
}

} // namespace

DanceMusic read_music(const XmlFile& f, const tinyxml2::XMLElement& e) {
    DanceMusic m;
    if (e.Attribute("Tempo")) read_tempo(f, e, m);
    if (e.Attribute("Meter")) read_meter(f, e, m);
    if (e.Attribute("Count")) {
        m.count = kCounts.begin()[f.choice(e, "Count", kCounts)];
    }
    return m;
}

} // namespace duet::danceplan
