// The step database (step_database.h).
#include "step_database.h"

#include "duet/bvh.h"

#include "duet/error.h"
#include "duet/files.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

namespace duet::stepspace {

namespace {

// Smallest spreads, so that a database where a parameter never varies does not divide by 0.
constexpr std::array<double, StepParams::size> kMinSpread{1, 1, 0.05, 1, 1, 0.05, 0.02, 0.02, 0.02, 0.05};

long long file_bytes(const std::string& path) {
    std::error_code ec;
    auto n = std::filesystem::file_size(path, ec);
    return ec ? -1 : (long long)n;
}

void append_double(std::string& out, double v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
    out += ' ';
    out.append(buf, r.ptr);
}

} // namespace

std::array<double, StepParams::size> StepDatabase::unit_weights() {
    std::array<double, StepParams::size> w;
    w.fill(1.0);
    return w;
}

StepDatabase StepDatabase::from_files(const std::vector<std::string>& paths) {
    StepDatabase db;
    for (const std::string& p : paths) {
        auto motion = std::make_shared<Motion>(read_bvh(p));
        db.add_clip(std::move(motion), p, file_bytes(p));
    }
    return db;
}

void StepDatabase::add_clip(std::shared_ptr<const Motion> motion, const std::string& path, long long bytes) {
    const int clip = int(clips_.size());
    ContactResult contacts = detect_contacts(*motion);
    StepExtraction ex = extract_steps(*motion, contacts.contacts, clip);
    ClipInfo info;
    info.path = path;
    info.bytes = bytes;
    info.frames = motion->frames();
    info.frame_time = motion->frame_time;
    info.contacts = int(contacts.contacts.size());
    info.rejected = ex.rejected;
    clips_.push_back(info);
    motions_.push_back(std::move(motion));
    for (const Step& s : ex.steps) {
        steps_.push_back(s);
        steps_.push_back(mirrored(s));
    }
    update_spread();
}

void StepDatabase::update_spread() {
    for (int d = 0; d < StepParams::size; ++d) {
        double sum = 0, sum2 = 0;
        for (const Step& s : steps_) {
            double v = s.params.array()[size_t(d)];
            sum += v;
            sum2 += v * v;
        }
        const double n = double(std::max<size_t>(steps_.size(), 1));
        const double mean = sum / n;
        spread_[size_t(d)] = std::max(kMinSpread[size_t(d)], std::sqrt(std::max(0.0, sum2 / n - mean * mean)));
    }
}

std::shared_ptr<const Motion> StepDatabase::motion(int clip) const {
    if (clip < 0 || clip >= int(clips_.size()))
        throw Error("step database: no clip " + std::to_string(clip) + " (expected 0 to " + std::to_string(int(clips_.size()) - 1) + ")");
    motions_.resize(clips_.size());
    auto& slot = motions_[size_t(clip)];
    if (!slot) slot = std::make_shared<Motion>(read_bvh(clips_[size_t(clip)].path));
    return slot;
}

std::vector<StepMatch> StepDatabase::query(const StepParams& target, Foot foot, int k,
                                           const std::array<double, StepParams::size>& weights,
                                           const std::vector<char>* clips) const {
    std::vector<StepMatch> all;
    const auto t = target.array();
    for (size_t i = 0; i < steps_.size(); ++i) {
        if (steps_[i].foot != foot) continue;
        if (clips && !(*clips)[size_t(steps_[i].clip)]) continue;
        const auto v = steps_[i].params.array();
        double d = 0;
        for (int x = 0; x < StepParams::size; ++x) {
            double diff = v[size_t(x)] - t[size_t(x)];
            if (StepParams::is_angle[size_t(x)]) diff = wrap_angle(diff);
            diff /= spread_[size_t(x)];
            d += weights[size_t(x)] * diff * diff;
        }
        all.push_back({int(i), d});
    }
    k = std::clamp(k, 0, int(all.size()));
    auto better = [](const StepMatch& a, const StepMatch& b) { return a.distance != b.distance ? a.distance < b.distance : a.step < b.step; };
    std::partial_sort(all.begin(), all.begin() + k, all.end(), better);
    all.resize(size_t(k));
    return all;
}

// ---- the cache file ------------------------------------------------------------------------
//
//   duet-stepdb 1
//   clips N
//   clip <bytes> <frames> <frame_time> <contacts> <rejected> <path to the end of the line>
//   steps M
//   step <clip> <foot 0|1> <mirrored 0|1> <start> <lift_off> <touch_down> <end>
//        <sup x z yaw> <f0 x z yaw> <f1 x z yaw> <10 parameters>        (one line)

std::string StepDatabase::serialize() const {
    std::string out = "duet-stepdb 1\nclips " + std::to_string(clips_.size()) + "\n";
    for (const ClipInfo& c : clips_) {
        out += "clip " + std::to_string(c.bytes) + " " + std::to_string(c.frames);
        append_double(out, c.frame_time);
        out += " " + std::to_string(c.contacts) + " " + std::to_string(c.rejected) + " " + c.path + "\n";
    }
    out += "steps " + std::to_string(steps_.size()) + "\n";
    for (const Step& s : steps_) {
        out += "step " + std::to_string(s.clip) + " " + std::to_string(int(s.foot)) + " " + std::to_string(int(s.mirrored)) + " " +
               std::to_string(s.start) + " " + std::to_string(s.lift_off) + " " + std::to_string(s.touch_down) + " " + std::to_string(s.end);
        for (const FootPlacement* p : {&s.sup, &s.f0, &s.f1}) {
            append_double(out, p->x);
            append_double(out, p->z);
            append_double(out, p->yaw);
        }
        for (double v : s.params.array()) append_double(out, v);
        out += '\n';
    }
    return out;
}

namespace {
// Reads whitespace-separated fields of one line, with errors that name the line.
class LineReader {
public:
    LineReader(std::string_view line, const std::string& name, long number) : line_(line), name_(name), number_(number) {}
    std::string_view word() {
        while (pos_ < line_.size() && (line_[pos_] == ' ' || line_[pos_] == '\t' || line_[pos_] == '\r')) ++pos_;
        size_t start = pos_;
        while (pos_ < line_.size() && line_[pos_] != ' ' && line_[pos_] != '\t' && line_[pos_] != '\r') ++pos_;
        return line_.substr(start, pos_ - start);
    }
    std::string_view rest() {
        while (pos_ < line_.size() && line_[pos_] == ' ') ++pos_;
        std::string_view r = line_.substr(pos_);
        while (!r.empty() && (r.back() == '\r' || r.back() == ' ')) r.remove_suffix(1);
        return r;
    }
    template <class T>
    T number(const char* what) {
        std::string_view w = word();
        T v{};
        auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
        if (w.empty() || ec != std::errc() || p != w.data() + w.size())
            fail("'" + std::string(w) + "' (expected " + what + ")");
        if constexpr (std::is_floating_point_v<T>)
            if (!std::isfinite(v)) fail("'" + std::string(w) + "' (expected a finite " + what + ")");
        return v;
    }
    void keyword(const char* k) {
        std::string_view w = word();
        if (w != k) fail("'" + std::string(w) + "' (expected '" + k + "')");
    }
    [[noreturn]] void fail(const std::string& m) const { throw Error(at_line(name_, number_, m)); }

private:
    std::string_view line_;
    const std::string& name_;
    long number_;
    size_t pos_ = 0;
};
} // namespace

StepDatabase StepDatabase::parse(std::string_view text, const std::string& name) {
    std::vector<std::string_view> lines;
    for (size_t p = 0; p < text.size();) {
        size_t e = text.find('\n', p);
        if (e == std::string_view::npos) e = text.size();
        lines.push_back(text.substr(p, e - p));
        p = e + 1;
    }
    size_t at = 0;
    auto next = [&](const char* what) {
        if (at >= lines.size()) throw Error(at_line(name, long(at + 1), std::string("file ends (expected ") + what + ")"));
        LineReader r(lines[at], name, long(at + 1));
        ++at;
        return r;
    };
    StepDatabase db;
    {
        LineReader r = next("'duet-stepdb 1'");
        r.keyword("duet-stepdb");
        if (r.number<int>("the version 1") != 1) r.fail("unsupported version (expected 1)");
    }
    LineReader cr = next("'clips N'");
    cr.keyword("clips");
    const long nclips = cr.number<long>("a clip count");
    if (nclips < 0 || size_t(nclips) > lines.size()) cr.fail("clip count " + std::to_string(nclips) + " (expected at most one per line)");
    for (long i = 0; i < nclips; ++i) {
        LineReader r = next("a clip line");
        r.keyword("clip");
        ClipInfo c;
        c.bytes = r.number<long long>("the file size");
        c.frames = r.number<int>("a frame count");
        c.frame_time = r.number<double>("a frame time");
        c.contacts = r.number<int>("a contact count");
        c.rejected = r.number<int>("a rejected count");
        c.path = std::string(r.rest());
        if (c.path.empty()) r.fail("no path (expected the clip's path at the end of the line)");
        db.clips_.push_back(c);
    }
    LineReader sr = next("'steps N'");
    sr.keyword("steps");
    const long nsteps = sr.number<long>("a step count");
    if (nsteps < 0 || size_t(nsteps) > lines.size()) sr.fail("step count " + std::to_string(nsteps) + " (expected at most one per line)");
    for (long i = 0; i < nsteps; ++i) {
        LineReader r = next("a step line");
        r.keyword("step");
        Step s;
        s.clip = r.number<int>("a clip index");
        if (s.clip < 0 || s.clip >= nclips) r.fail("clip index " + std::to_string(s.clip) + " (expected 0 to " + std::to_string(nclips - 1) + ")");
        int foot = r.number<int>("a foot (0 or 1)");
        if (foot != 0 && foot != 1) r.fail("foot " + std::to_string(foot) + " (expected 0 or 1)");
        s.foot = Foot(foot);
        s.mirrored = r.number<int>("a mirrored flag (0 or 1)") != 0;
        s.start = r.number<int>("a frame");
        s.lift_off = r.number<int>("a frame");
        s.touch_down = r.number<int>("a frame");
        s.end = r.number<int>("a frame");
        for (FootPlacement* p : {&s.sup, &s.f0, &s.f1}) {
            p->x = r.number<double>("a placement x");
            p->z = r.number<double>("a placement z");
            p->yaw = r.number<double>("a placement yaw");
        }
        std::array<double, StepParams::size> a;
        for (double& v : a) v = r.number<double>("a step parameter");
        s.params = StepParams::from_array(a);
        if (!r.word().empty()) r.fail("extra fields (expected " + std::to_string(8 + 9 + StepParams::size) + " fields)");
        db.steps_.push_back(s);
    }
    db.motions_.resize(db.clips_.size());
    db.update_spread();
    return db;
}

void StepDatabase::save(const std::string& path) const { write_file_atomic(path, serialize()); }

StepDatabase StepDatabase::load(const std::string& path, bool check_clips) {
    StepDatabase db = parse(read_file(path), path);
    if (check_clips)
        for (const ClipInfo& c : db.clips_) {
            long long now = file_bytes(c.path);
            if (now != c.bytes)
                throw Error(path + ": clip '" + c.path + "' is " + (now < 0 ? std::string("missing") : std::to_string(now) + " bytes") +
                            ", the cache recorded " + std::to_string(c.bytes) + " bytes (expected the same file; rebuild the cache)");
        }
    return db;
}

} // namespace duet::stepspace

#include "procedural_steps.h"

#include <cstdlib>
#include <unistd.h>

namespace duet::stepspace {

static std::vector<std::string> bvh_files_in(const std::string& dir) {
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec))
        if (e.is_regular_file() && e.path().extension() == ".bvh") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

std::string find_builtin_steps_dir() {
    std::vector<std::string> candidates{"media/steps"};
    if (const char* src = std::getenv("DUET_SOURCE_DIR")) candidates.push_back(std::string(src) + "/media/steps");
    char exe[4096];
    ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n > 0) {
        exe[n] = 0;
        candidates.push_back((std::filesystem::path(exe).parent_path().parent_path() / "share/duet/media/steps").string());
    }
    for (const std::string& c : candidates)
        if (!bvh_files_in(c).empty()) return c;
    return "";
}

StepDatabase builtin_database() {
    const std::string dir = find_builtin_steps_dir();
    if (!dir.empty()) return StepDatabase::from_files(bvh_files_in(dir));
    StepDatabase db;
    for (ProceduralClip& c : make_builtin_clips())
        db.add_clip(std::make_shared<Motion>(std::move(c.motion)), "procedural:" + c.name);
    return db;
}

} // namespace duet::stepspace
