// parts.h: which part of the song (which rules category) each beat belongs to.
//
// Without markers: `parts` gives each category the fraction of the song's beats at which its
// part ends, e.g. {Intro = 0.1, Beginning = 0.3, Middle = 0.85}; categories go in the rules
// file's order, a category left out gets an empty part, the last one always runs to the end.
// Without `parts`, the categories share the song equally.
// With markers (Song::sections): each marker starts a part at its beat (rounded to the nearest
// beat) that runs to the next marker. A marker whose name is a category's name, or starts with
// it followed by a non-letter ("Intro", "middle 2", "Ending-fade"), case-insensitively, picks
// that category; any other marker's part takes the category that the fractions give its first
// beat. Beats before the first marker follow the fractions too.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "duet/song.h"
#include "rules.h"

namespace duet::danceplan {

using PartFractions = std::vector<std::pair<std::string, double>>;

// The end fraction of each category's part (parallel to rules.categories). Throws duet::Error
// for a name that is no category (listing them), a fraction outside [0, 1], or parts out of order.
std::vector<double> part_ends(const Rules& rules, const PartFractions& parts);

// The category of beat `beat` of `beats` by fractions (-1 when the rules have no categories).
int category_by_fraction(const std::vector<double>& ends, long long beat, long long beats);

// The category index of every beat 0..beats-1 of the song.
std::vector<int> song_parts(const Song& song, int beats, const Rules& rules, const std::vector<double>& ends);

// The category a marker name picks, or -1 when it names none.
int category_of_marker(const Rules& rules, const std::string& name);

} // namespace duet::danceplan
