// chart.h: the danceplan at a glance — a top-down chart of every footprint of both dancers,
// one small panel per leader move, each footprint numbered by its beat, moves labelled.
#pragma once

#include "drawing.h"
#include "footprints.h"

#include "duet/danceplan.h"

#include <string>

namespace duet::viewer {

struct ChartOptions {
    int panel = 250;   // px, each panel is square
    int columns = 6;
};

// The chart as a display list (the footprints must come from this plan).
Drawing chart_drawing(const DancePlan& plan, const Footprints& prints, const ChartOptions& options = {});

// Writes the chart to `path`: SVG for .svg, PNG for .png (atomically). Throws duet::Error for
// another extension.
void write_chart(const DancePlan& plan, const Footprints& prints, const std::string& path, const ChartOptions& options = {});

} // namespace duet::viewer
