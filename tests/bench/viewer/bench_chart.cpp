// bench_chart: the danceplan chart of a 30-minute song (180 bpm, 5400 beats, 675 panels):
// the whole SVG, the PNG pages (write_chart), and one page's two costs, rasterizing (to_image)
// and compressing (encode_png level 9). Run from the source folder:
//   build/tests/bench/bench_chart
#include <benchmark/benchmark.h>

#include "chart.h"
#include "generate.h"
#include "steady_song.h"
#include "test_support.h"

#include "duet/files.h"

using namespace duet;
using namespace duet::viewer;

namespace {

struct Long {
    DancePlan plan;
    Footprints prints;
    Long() {
        using namespace duet::danceplan;
        Rules rules = load_rules(read_file("media/salsa/rules.xml"), "media/salsa/rules.xml");
        MoveSet moves = load_moves(read_file("media/salsa/moves.xml"), "media/salsa/moves.xml");
        GenerateOptions o;
        o.seed = 7;
        plan = generate(steady_song(180, 180 * 30), rules, moves, o);
        prints = footprints_of(plan);
    }
};

const Long& long_plan() {
    static const Long l;
    return l;
}

void chart_svg_30min(benchmark::State& state) {
    const Long& l = long_plan();
    std::string dir = duet::test::temp_dir("bench-chart");
    for (auto _ : state) benchmark::DoNotOptimize(write_chart(l.plan, l.prints, dir + "/c.svg"));
}

void chart_png_30min(benchmark::State& state) {
    const Long& l = long_plan();
    std::string dir = duet::test::temp_dir("bench-chart");
    size_t files = 0;
    for (auto _ : state) files = write_chart(l.plan, l.prints, dir + "/c.png").size();
    state.counters["files"] = double(files);
}

void page_raster(benchmark::State& state) {
    const Long& l = long_plan();
    Drawing page = chart_pages(l.plan, l.prints).front();
    for (auto _ : state) benchmark::DoNotOptimize(to_image(page).rgba.data());
    state.counters["pixels"] = double(page.width) * page.height;
}

void page_png(benchmark::State& state) {
    const Long& l = long_plan();
    Image img = to_image(chart_pages(l.plan, l.prints).front());
    for (auto _ : state) benchmark::DoNotOptimize(encode_png(img, 9));
}

} // namespace

BENCHMARK(chart_svg_30min)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(chart_png_30min)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK(page_raster)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(page_png)->Unit(benchmark::kMillisecond)->UseRealTime();
