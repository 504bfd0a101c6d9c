// The footplan CSV format (footplan_csv.h).
#include "footplan_csv.h"

#include "duet/error.h"
#include "duet/files.h"
#include "duet/motion.h"

#include <charconv>
#include <cmath>
#include <vector>

namespace duet::stepspace {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr const char* kMagic = "# duet footplan 1";
constexpr const char* kHeader =
    "beat,move,foot,start,lift_off,touch_down,end,f0_x,f0_z,f0_yaw,f1_x,f1_z,f1_yaw,sup_x,sup_z,sup_yaw";
constexpr int kColumns = 16;

// Times, distances and angles beyond this are no footplan's (a CSV that says 1e57 cm is refused
// when read), and every number within it fits the writer's buffer in fixed notation.
constexpr double kLargest = 1e9;

void number(std::string& out, double v) {
    if (v == 0) v = 0;  // no "-0.000000"
    if (!(std::abs(v) <= kLargest)) throw Error("footplan: " + std::to_string(v) + " cannot be written (expected a number within +-1e9)");
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 6);
    std::string_view s(buf, size_t(r.ptr - buf));
    if (s == "-0.000000") s = "0.000000";
    out.append(s);
}

void placement(std::string& out, const FootPlacement& p, const char* sep) {
    number(out, p.x), out += sep, number(out, p.z), out += sep, number(out, p.yaw / kDeg);
}

std::string quoted(const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) {
        if (c == '"') q += '"';
        q += c;
    }
    return q + "\"";
}

// Splits one CSV row into fields (RFC 4180 quotes); throws on an unclosed quote.
std::vector<std::string> split_row(std::string_view line, const std::string& name, long number) {
    std::vector<std::string> fields(1);
    bool in_quotes = false;
    for (size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (in_quotes) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') fields.back() += '"', ++i;
            else if (c == '"') in_quotes = false;
            else fields.back() += c;
        } else if (c == '"' && fields.back().empty()) {
            in_quotes = true;
        } else if (c == ',') {
            fields.emplace_back();
        } else {
            fields.back() += c;
        }
    }
    if (in_quotes) throw Error(at_line(name, number, "unclosed quote (expected a closing '\"' before the end of the line)"));
    return fields;
}

double parse_number(std::string_view s, const std::string& name, long line, const std::string& what) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    double v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v))
        throw Error(at_line(name, line, "'" + std::string(s) + "' (expected a number: " + what + ")"));
    if (std::abs(v) > kLargest)
        throw Error(at_line(name, line, "'" + std::string(s) + "' is out of range (expected " + what + ", within +-1e9)"));
    return v;
}

// "left: x, z, yaw" -> a placement.
FootPlacement parse_placement(std::string_view value, const std::string& name, long line, const char* key) {
    std::vector<std::string> parts = split_row(value, name, line);
    if (parts.size() != 3)
        throw Error(at_line(name, line, std::string(key) + ": " + std::to_string(parts.size()) +
                                            " values (expected x, z, yaw: 3 numbers separated by commas)"));
    FootPlacement p;
    p.x = parse_number(parts[0], name, line, std::string(key) + " x in cm");
    p.z = parse_number(parts[1], name, line, std::string(key) + " z in cm");
    p.yaw = wrap_angle(parse_number(parts[2], name, line, std::string(key) + " yaw in degrees") * kDeg);
    return p;
}

} // namespace

std::string format_footplan_csv(const DancerFootplan& fp) {
    std::string out;
    out += kMagic;
    out += "\n"
           "# A StepSpace footplan: one row per footstep, in time order. World frame: Y up, x and z on\n"
           "# the floor in cm, yaw in degrees about +Y (counter-clockwise seen from above; a yaw of 0\n"
           "# faces +X, 90 faces -Z). Times in seconds from the start of the song.\n"
           "# Columns: beat = 1-based song beat of the touch-down (0: none); move = the danceplan move;\n"
           "# foot = the active foot (left|right); start, lift_off, touch_down, end = the step's\n"
           "# stance, swing, stance; f0 = active foot before, f1 = after, sup = the support foot.\n";
    out += "# dancer: " + fp.dancer + "\n# duration: ";
    number(out, fp.duration);
    out += "\n# left: ";
    placement(out, fp.left, ", ");
    out += "\n# right: ";
    placement(out, fp.right, ", ");
    out += "\n";
    out += kHeader;
    out += "\n";
    for (const Footstep& s : fp.steps) {
        out += std::to_string(s.beat + 1) + "," + quoted(s.move) + "," + foot_name(s.foot);
        for (double t : {s.start, s.lift_off, s.touch_down, s.end}) out += ",", number(out, t);
        for (const FootPlacement* p : {&s.f0, &s.f1, &s.sup}) out += ",", placement(out, *p, ",");
        out += "\n";
    }
    return out;
}

void write_footplan_csv(const std::string& path, const DancerFootplan& plan) {
    write_file_atomic(path, format_footplan_csv(plan));
}

DancerFootplan parse_footplan_csv(std::string_view text, const std::string& name) {
    DancerFootplan fp;
    bool have_dancer = false, have_duration = false, have_left = false, have_right = false, have_header = false;
    long line_no = 0;
    size_t pos = 0;
    while (pos < text.size()) {
        size_t e = text.find('\n', pos);
        if (e == std::string_view::npos) e = text.size();
        std::string_view line = text.substr(pos, e - pos);
        pos = e + 1;
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (line_no == 1) {
            if (line != kMagic) throw Error(at_line(name, 1, "'" + std::string(line.substr(0, 40)) + "' (expected '" + kMagic + "')"));
            continue;
        }
        if (line.empty()) continue;
        if (line.front() == '#') {
            std::string_view body = line.substr(1);
            while (!body.empty() && body.front() == ' ') body.remove_prefix(1);
            auto key_is = [&](std::string_view key) {
                if (body.substr(0, key.size()) != key) return false;
                body.remove_prefix(key.size());
                while (!body.empty() && body.front() == ' ') body.remove_prefix(1);
                return true;
            };
            if (key_is("dancer:")) fp.dancer = std::string(body), have_dancer = true;
            else if (key_is("duration:")) fp.duration = parse_number(body, name, line_no, "duration in seconds"), have_duration = true;
            else if (key_is("left:")) fp.left = parse_placement(body, name, line_no, "left"), have_left = true;
            else if (key_is("right:")) fp.right = parse_placement(body, name, line_no, "right"), have_right = true;
            continue;
        }
        if (!have_header) {
            if (line != kHeader) throw Error(at_line(name, line_no, "'" + std::string(line.substr(0, 60)) + "' (expected the column header '" + kHeader + "')"));
            if (!have_dancer || !have_duration || !have_left || !have_right)
                throw Error(at_line(name, line_no, std::string("the header comments lack '") +
                                                       (!have_dancer ? "dancer" : !have_duration ? "duration" : !have_left ? "left" : "right") +
                                                       ":' (expected dancer, duration, left and right before the columns)"));
            have_header = true;
            continue;
        }
        const std::vector<std::string> f = split_row(line, name, line_no);
        if (int(f.size()) != kColumns)
            throw Error(at_line(name, line_no, std::to_string(f.size()) + " fields (expected " + std::to_string(kColumns) + ": " + kHeader + ")"));
        Footstep s;
        const double beat = parse_number(f[0], name, line_no, "field 1, beat (an integer, 0 for none)");
        if (beat != std::floor(beat) || beat < 0 || beat > 1e9)
            throw Error(at_line(name, line_no, "field 1, beat '" + f[0] + "' (expected an integer, 0 or more)"));
        s.beat = int(beat) - 1;
        s.move = f[1];
        if (f[2] == "left") s.foot = Foot::Left;
        else if (f[2] == "right") s.foot = Foot::Right;
        else throw Error(at_line(name, line_no, "field 3, foot '" + f[2] + "' (expected left or right)"));
        static const char* kTimes[] = {"start", "lift_off", "touch_down", "end"};
        double* times[] = {&s.start, &s.lift_off, &s.touch_down, &s.end};
        for (int i = 0; i < 4; ++i)
            *times[i] = parse_number(f[size_t(3 + i)], name, line_no, "field " + std::to_string(4 + i) + ", " + kTimes[i] + " in seconds");
        if (!(s.start <= s.lift_off && s.lift_off <= s.touch_down && s.touch_down <= s.end))
            throw Error(at_line(name, line_no, "times out of order (expected start <= lift_off <= touch_down <= end)"));
        FootPlacement* places[] = {&s.f0, &s.f1, &s.sup};
        static const char* kPlaces[] = {"f0", "f1", "sup"};
        for (int p = 0; p < 3; ++p) {
            const int c = 7 + 3 * p;
            places[p]->x = parse_number(f[size_t(c)], name, line_no, "field " + std::to_string(c + 1) + ", " + kPlaces[p] + "_x in cm");
            places[p]->z = parse_number(f[size_t(c + 1)], name, line_no, "field " + std::to_string(c + 2) + ", " + kPlaces[p] + "_z in cm");
            places[p]->yaw = wrap_angle(parse_number(f[size_t(c + 2)], name, line_no,
                                                     "field " + std::to_string(c + 3) + ", " + kPlaces[p] + "_yaw in degrees") * kDeg);
        }
        if (!fp.steps.empty() && s.touch_down < fp.steps.back().touch_down)
            throw Error(at_line(name, line_no, "touch_down before the previous row's (expected rows in time order)"));
        fp.steps.push_back(std::move(s));
    }
    if (line_no == 0) throw Error(at_line(name, 1, "empty file (expected '" + std::string(kMagic) + "')"));
    if (!have_header) throw Error(at_line(name, line_no, std::string("file ends (expected the column header '") + kHeader + "')"));
    return fp;
}

DancerFootplan read_footplan_csv(const std::string& path) { return parse_footplan_csv(read_file(path), path); }

} // namespace duet::stepspace
