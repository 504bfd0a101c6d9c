// chart_overview.h: the whole song on one page — each dancer's moves as coloured blocks on a
// timeline of beats, the song's sections above them, wrapped into rows of a fixed length. For
// plans too long for one chart page, where the panels no longer show the shape of the dance.
#pragma once

#include "drawing.h"

#include "duet/danceplan.h"
#include "duet/song.h"

#include <vector>

namespace duet::viewer {

constexpr int kOverviewBeatsPerRow = 480;  // about 2.7 minutes of salsa at 180 bpm

// `sections` may be empty (a plan without its song).
Drawing overview_drawing(const DancePlan& plan, const std::vector<Section>& sections);

} // namespace duet::viewer
