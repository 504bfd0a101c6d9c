// chart.h: the danceplan at a glance — a top-down chart of every footprint of both dancers,
// one small panel per leader move, each footprint numbered by its beat, moves labelled.
#pragma once

#include "drawing.h"
#include "footprints.h"

#include "duet/danceplan.h"
#include "duet/song.h"

#include <string>
#include <vector>

namespace duet::viewer {

struct ChartOptions {
    int panel = 250;   // px, each panel is square
    int columns = 6;
    // Pixels a PNG page may hold (at least one row of panels): 10 M pixels are 40 MB as RGBA,
    // 21 rows of the default 6 x 250 px panels, about 126 moves (7 minutes of salsa).
    long long page_pixels = 10'000'000;
    std::vector<Section> sections;  // the song's, shown above the overview's timeline
};

// The chart as a display list (the footprints must come from this plan).
Drawing chart_drawing(const DancePlan& plan, const Footprints& prints, const ChartOptions& options = {});

// The chart as PNG pages of at most options.page_pixels each; exactly {chart_drawing} when
// the whole chart fits one page.
std::vector<Drawing> chart_pages(const DancePlan& plan, const Footprints& prints, const ChartOptions& options = {});

// The file of page `page` (1-based) of a chart written to `path`: page 1 is `path` itself,
// then danceplan-2.png, danceplan-3.png ...; with a `tag`, danceplan-<tag>.png.
std::string chart_page_path(const std::string& path, int page, const std::string& tag = "");

// Writes the chart to `path` (atomically): SVG for .svg, one file however long; PNG for .png,
// in pages (chart_pages, chart_page_path). A chart of more than one page also gets its overview
// (chart_overview.h) beside it as <name>-overview.svg / .png. Returns the files written, page 1
// first. Throws duet::Error for another extension.
std::vector<std::string> write_chart(const DancePlan& plan, const Footprints& prints, const std::string& path,
                                     const ChartOptions& options = {});

} // namespace duet::viewer
