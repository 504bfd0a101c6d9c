// music.h: the music a dance is danced to, as its rules file declares it (docs/formats.md,
// "Rules"): the tempo range in counted beats per minute, the meter, and what one counted beat is.
//
//   <DanceRules Tempo="150-220" Meter="4/4" Count="quarter">
//
// Every attribute is optional (the thesis' appendix files have none): a dance without them
// says nothing about its music, and the tools fall back to their own defaults.
#pragma once

#include <optional>
#include <string>

namespace tinyxml2 { class XMLElement; }

namespace duet::danceplan {

class XmlFile;

struct DanceMusic {
    std::optional<double> min_bpm, max_bpm;  // Tempo="MIN-MAX": counted beats per minute
    std::optional<int> numerator, denominator;  // Meter="N/D"
    std::optional<std::string> count;        // Count: quarter, eighth, half, dotted-quarter, ... (lower case)
    bool empty() const { return !min_bpm && !numerator && !count; }
};

// Reads Tempo, Meter and Count of `e` (the <DanceRules> root); a malformed value fails with
// file:line and what is expected.
DanceMusic read_music(const XmlFile& f, const tinyxml2::XMLElement& e);

} // namespace duet::danceplan
