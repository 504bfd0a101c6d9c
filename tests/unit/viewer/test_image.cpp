// PNG round trips, the chart's SVG and PNG, and ffmpeg's command line.
#include <doctest/doctest.h>

#include "chart.h"
#include "encoder.h"
#include "image.h"
#include "yuv.h"
#include "plans.h"
#include "test_support.h"

#include "duet/error.h"
#include "duet/files.h"

#include <algorithm>
#include <filesystem>

using namespace duet;
using namespace duet::viewer;

namespace {
int count(const std::string& hay, const std::string& needle) {
    int n = 0;
    for (size_t p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + 1)) ++n;
    return n;
}
} // namespace

TEST_CASE("PNG encoding round-trips every pixel, and bad bytes are a clear error") {
    Image img(7, 5);
    for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = uint8_t(i * 37 % 251);
    for (int level : {1, 9}) {
        Image back = decode_png(encode_png(img, level), "mem.png");
        REQUIRE(back.width == 7);
        REQUIRE(back.height == 5);
        CHECK(back.rgba == img.rgba);
        CHECK(mean_abs_difference(img, back) == 0);
    }
    CHECK_THROWS_WITH_AS(decode_png("not a png", "x.png"), doctest::Contains("x.png: byte 0"), Error);
    std::string png = encode_png(img, 1);
    CHECK_THROWS_AS(decode_png(std::string_view(png).substr(0, png.size() / 2), "half.png"), Error);
    CHECK_THROWS_AS(mean_abs_difference(img, Image(3, 3)), Error);
}

TEST_CASE("the chart holds one footprint per planned step, numbered by beat, moves labelled") {
    DancePlan plan = plans::mambo_plan(3);
    Footprints prints = footprints_of(plan);
    std::string svg = to_svg(chart_drawing(plan, prints));
    CHECK(count(svg, "class=\"step\"") == plans::moving_steps(plan));
    CHECK(count(svg, "data-dancer=\"leader\"") == 18);
    CHECK(count(svg, "class=\"panel\"") == 3);  // one panel per leader move
    CHECK(count(svg, "class=\"beat\"") == plans::moving_steps(plan));
    CHECK(svg.find(">beats 9-16<") != std::string::npos);
    CHECK(svg.find(">L Mambo<") != std::string::npos);
    CHECK(svg.find(">P Mambo_P<") != std::string::npos);
    CHECK(svg.find(">17<") != std::string::npos);  // beat 17's number
}

TEST_CASE("the chart's PNG shows both dancers' colours, and the file is written by extension") {
    DancePlan plan = plans::mambo_plan(1);
    Footprints prints = footprints_of(plan);
    std::string dir = duet::test::temp_dir("viewer-chart");
    write_chart(plan, prints, dir + "/plan.png");
    write_chart(plan, prints, dir + "/plan.svg");
    Image img = decode_png(read_file(dir + "/plan.png"), "plan.png");
    int blue = 0, red = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const uint8_t* p = img.at(x, y);
            blue += p[2] > 180 && p[0] < 120;
            red += p[0] > 180 && p[2] < 120;
        }
    CHECK(blue > 100);
    CHECK(red > 100);
    CHECK(std::filesystem::file_size(dir + "/plan.svg") > 1000);
    CHECK_THROWS_WITH_AS(write_chart(plan, prints, dir + "/plan.pdf"), doctest::Contains("expected one of: .svg, .png"), Error);
    // Same plan, same bytes.
    std::string a = read_file(dir + "/plan.png");
    write_chart(plan, prints, dir + "/plan2.png");
    CHECK(read_file(dir + "/plan2.png") == a);
}

TEST_CASE("drawing in bands gives the pixels of drawing all at once") {
    DancePlan plan = plans::mambo_plan(4);
    Drawing d = chart_drawing(plan, footprints_of(plan));
    Image whole = to_image(d, d.height);
    for (int band : {1, 7, 96}) {
        INFO("band of " << band << " rows");
        CHECK(to_image(d, band).rgba == whole.rgba);
    }
}

TEST_CASE("a long chart comes in PNG pages of bounded size, with an overview; the SVG stays one file") {
    DancePlan plan = plans::mambo_plan(40);  // 40 panels: 7 rows of 6
    Footprints prints = footprints_of(plan);
    std::string dir = duet::test::temp_dir("viewer-chart-pages");
    ChartOptions o;
    o.page_pixels = 1500LL * (30 + 3 * 314);  // three rows of panels a page
    o.sections = {Section{"Intro", 0, 0}, Section{"Montuno", 40, 120}};
    auto png = write_chart(plan, prints, dir + "/plan.png", o);
    REQUIRE(png.size() == 4);  // 7 rows: pages of 3, 3 and 1, and the overview
    CHECK(png[0] == dir + "/plan.png");
    CHECK(png[1] == dir + "/plan-2.png");
    CHECK(png[2] == dir + "/plan-3.png");
    CHECK(png[3] == dir + "/plan-overview.png");
    for (int i = 0; i < 3; ++i) {
        Image page = decode_png(read_file(png[i]), png[i]);
        CHECK(page.width == 1500);
        CHECK(page.height <= 30 + 3 * 314);
    }
    auto svg = write_chart(plan, prints, dir + "/plan.svg", o);
    REQUIRE(svg.size() == 2);
    CHECK(read_file(svg[0]) == to_svg(chart_drawing(plan, prints, o)));
    std::string overview = read_file(svg[1]);
    CHECK(svg[1] == dir + "/plan-overview.svg");
    CHECK(count(overview, "class=\"leader\"") == 40);  // one block a leader move
    CHECK(overview.find(">Montuno<") != std::string::npos);
    // The panels of all pages are the chart's panels.
    int panels = 0;
    for (const Drawing& page : chart_pages(plan, prints, o)) panels += count(to_svg(page), "class=\"panel\"");
    CHECK(panels == 40);
}

TEST_CASE("a chart that fits one page is the one file it always was") {
    DancePlan plan = plans::mambo_plan(5);
    Footprints prints = footprints_of(plan);
    std::string dir = duet::test::temp_dir("viewer-chart-one");
    auto files = write_chart(plan, prints, dir + "/plan.png");
    REQUIRE(files.size() == 1);
    CHECK(read_file(files[0]) == encode_png(to_image(chart_drawing(plan, prints)), 9));
    CHECK(!std::filesystem::exists(dir + "/plan-2.png"));
    CHECK(!std::filesystem::exists(dir + "/plan-overview.png"));
    CHECK(chart_page_path("out/danceplan.png", 3) == "out/danceplan-3.png");
    CHECK(chart_page_path("out/danceplan.svg", 0, "overview") == "out/danceplan-overview.svg");
}

TEST_CASE("ffmpeg gets raw yuv420p on stdin, the audio trimmed to the video, and bit-exact flags") {
    EncoderOptions o;
    o.path = "out/.duet.mp4.partial";
    o.format = muxer_for("out/duet.mp4");
    o.width = 640;
    o.height = 360;
    o.fps = 30;
    o.audio = "song.wav";
    o.audio_from = 2;
    o.audio_length = 5;
    auto a = ffmpeg_arguments(o);
    auto has = [&](const std::string& x, const std::string& y) {
        for (size_t i = 0; i + 1 < a.size(); ++i)
            if (a[i] == x && a[i + 1] == y) return true;
        return false;
    };
    CHECK(has("-s", "640x360"));
    CHECK(has("-pix_fmt", "yuv420p"));
    auto input_format = std::find(a.begin(), a.end(), "-pix_fmt");  // the first is the input's
    REQUIRE(input_format != a.end());
    CHECK(*(input_format + 1) == "yuv420p");
    CHECK(std::find(a.begin(), a.end(), "rgba") == a.end());
    CHECK(has("-i", "pipe:0"));
    CHECK(has("-i", "song.wav"));
    CHECK(has("-map", "1:a"));
    CHECK(has("-f", "mp4"));
    CHECK(has("-fflags", "+bitexact"));
    CHECK(a.back() == o.path);
    CHECK(muxer_for("x.MKV") == "matroska");
    CHECK_THROWS_WITH_AS(muxer_for("x.gif"), doctest::Contains("expected one of"), Error);
}

TEST_CASE("a frame as yuv420p: BT.601 limited range, each chroma sample the mean of its 2 x 2 pixels") {
    // 4 x 2 pixels: a white and a black column pair on the left, pure red on the right.
    Image img(4, 2);
    auto set = [&](int x, int y, uint8_t r, uint8_t g, uint8_t b) {
        uint8_t* p = img.at(x, y);
        p[0] = r, p[1] = g, p[2] = b, p[3] = 255;
    };
    for (int y = 0; y < 2; ++y) {
        set(0, y, 255, 255, 255);
        set(1, y, 0, 0, 0);
        set(2, y, 255, 0, 0);
        set(3, y, 255, 0, 0);
    }
    std::vector<uint8_t> yuv;
    to_yuv420p(img, yuv);
    REQUIRE(yuv.size() == 8 + 2 + 2);
    // Y rows: white 235, black 16, red 81 (ITU-R BT.601's 16 + 65.481 R + 128.553 G + 24.966 B).
    CHECK(std::vector<uint8_t>(yuv.begin(), yuv.begin() + 8) == std::vector<uint8_t>{235, 16, 81, 81, 235, 16, 81, 81});
    // U then V: grey (the mean of white and black) is neutral; red is U 90, V 240.
    CHECK(int(yuv[8]) == 128);
    CHECK(int(yuv[9]) == 90);
    CHECK(int(yuv[10]) == 128);
    CHECK(int(yuv[11]) == 240);
    CHECK_THROWS_WITH_AS(to_yuv420p(Image(3, 2), yuv), doctest::Contains("even"), Error);
}
