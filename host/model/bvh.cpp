// BVH reader and writer (bvh.h). The hierarchy is read token by token with an explicit stack
// (no recursion, so deep nesting cannot overflow); the frames line by line with from_chars.
#include "duet/bvh.h"

#include "duet/error.h"
#include "duet/files.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>

namespace duet {

namespace {

constexpr double kDeg = M_PI / 180.0;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

// A cursor over the text that knows its line number.
class Cursor {
public:
    Cursor(std::string_view text, std::string_view name) : text_(text), name_(name) {}

    // The next whitespace-separated token, or "" at the end of the text.
    std::string_view token() {
        skip_space();
        size_t start = pos_;
        while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
        token_line_ = line_;
        // At the end, report the last line rather than the empty one after its line end.
        if (start == text_.size() && line_ > 1 && !text_.empty() && text_.back() == '\n') token_line_ = line_ - 1;
        return text_.substr(start, pos_ - start);
    }
    // The rest of the current line, trimmed (joint names may hold spaces).
    std::string_view rest_of_line() {
        while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
        size_t start = pos_;
        while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r') ++pos_;
        size_t end = pos_;
        while (end > start && is_space(text_[end - 1])) --end;
        token_line_ = line_;
        return text_.substr(start, end - start);
    }
    // The next line (without its line end), or false at the end of the text.
    bool line(std::string_view& out) {
        if (pos_ >= text_.size()) return false;
        size_t start = pos_;
        const void* nl = std::memchr(text_.data() + pos_, '\n', text_.size() - pos_);
        size_t end = nl ? size_t(static_cast<const char*>(nl) - text_.data()) : text_.size();
        pos_ = nl ? end + 1 : end;
        token_line_ = line_;
        if (nl) ++line_;
        out = text_.substr(start, end - start);
        return true;
    }
    // Moves to the start of the next line (after a header line such as "Frame Time: x").
    void finish_line() {
        while (pos_ < text_.size() && text_[pos_] != '\n') {
            if (!is_space(text_[pos_])) fail("unexpected '" + std::string(1, text_[pos_]) + "' after the value (expected the end of the line)");
            ++pos_;
        }
        if (pos_ < text_.size()) { ++pos_; ++line_; }
    }
    size_t remaining() const { return text_.size() - pos_; }
    long line_number() const { return token_line_; }

    [[noreturn]] void fail(std::string_view message) const { throw Error(at_line(name_, token_line_, message)); }

    double number(std::string_view what) {
        std::string_view t = token();
        if (t.empty()) fail("file ends where " + std::string(what) + " was expected");
        return parse_number(t, what);
    }
    double parse_number(std::string_view t, std::string_view what) const {
        double v = 0;
        const char* first = t.data();
        if (*first == '+') ++first;  // from_chars refuses a leading '+'
        auto [end, ec] = std::from_chars(first, t.data() + t.size(), v);
        if (ec != std::errc() || end != t.data() + t.size())
            fail("'" + std::string(t) + "' is not a number (expected " + std::string(what) + ")");
        if (!std::isfinite(v)) fail("'" + std::string(t) + "' is not a finite number (expected " + std::string(what) + ")");
        return v;
    }
    void expect(std::string_view word, std::string_view where) {
        std::string_view t = token();
        if (t != word)
            fail((t.empty() ? std::string("file ends") : "unexpected '" + std::string(t) + "'") + " " + std::string(where) +
                 " (expected '" + std::string(word) + "')");
    }

private:
    void skip_space() {
        while (pos_ < text_.size() && is_space(text_[pos_])) {
            if (text_[pos_] == '\n') ++line_;
            ++pos_;
        }
    }
    std::string_view text_;
    std::string_view name_;
    size_t pos_ = 0;
    long line_ = 1;
    long token_line_ = 1;
};

bool parse_channel(std::string_view t, Channel& c) {
    static const std::array<std::pair<const char*, Channel>, 6> names{{{"Xposition", Channel::Xposition},
        {"Yposition", Channel::Yposition}, {"Zposition", Channel::Zposition}, {"Xrotation", Channel::Xrotation},
        {"Yrotation", Channel::Yrotation}, {"Zrotation", Channel::Zrotation}}};
    for (auto& [n, ch] : names)
        if (t == n) { c = ch; return true; }
    return false;
}

bool is_rotation(Channel c) { return c == Channel::Xrotation || c == Channel::Yrotation || c == Channel::Zrotation; }
int axis_of(Channel c) { return int(c) % 3; }  // X=0, Y=1, Z=2 for both kinds

void read_offset(Cursor& in, glm::dvec3& offset, double scale) {
    for (int i = 0; i < 3; ++i) offset[i] = in.number("an OFFSET coordinate") * scale;
}

void read_channels(Cursor& in, Joint& joint, bool is_root) {
    if (!joint.channels.empty()) in.fail("second CHANNELS line for joint '" + joint.name + "' (expected one)");
    double n = in.number("a channel count");
    if (n != std::floor(n) || n < 0 || n > 6)
        in.fail("channel count " + std::to_string(n) + " for joint '" + joint.name + "' (expected 0 to 6)");
    unsigned seen = 0;
    for (int i = 0; i < int(n); ++i) {
        std::string_view t = in.token();
        Channel c;
        if (!parse_channel(t, c))
            in.fail("'" + std::string(t.empty() ? "end of file" : t) + "' is not a channel name; joint '" + joint.name +
                    "' declares " + std::to_string(int(n)) + " channels but lists " + std::to_string(i) +
                    " (expected one of: Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation)");
        if (seen & (1u << int(c))) in.fail("channel " + std::string(t) + " listed twice for joint '" + joint.name + "'");
        if (!is_root && !is_rotation(c))
            in.fail("position channel " + std::string(t) + " on joint '" + joint.name + "' (expected rotation channels; positions only on the root)");
        seen |= 1u << int(c);
        joint.channels.push_back(c);
    }
}

void read_hierarchy(Cursor& in, Skeleton& skeleton, double scale) {
    in.expect("HIERARCHY", "at the start of the file");
    std::string_view t = in.token();
    if (t != "ROOT") in.fail("unexpected '" + std::string(t) + "' (expected 'ROOT')");
    struct Open { int joint; long line; };
    std::vector<Open> stack;
    auto open_joint = [&](int parent) {
        Joint j;
        j.parent = parent;
        j.name = std::string(in.rest_of_line());
        if (j.name.empty()) in.fail("joint without a name (expected a name after ROOT or JOINT)");
        if (skeleton.find(j.name) >= 0) in.fail("joint name '" + j.name + "' used twice (expected unique names)");
        skeleton.joints.push_back(std::move(j));
        in.expect("{", "after joint '" + skeleton.joints.back().name + "'");
        stack.push_back({skeleton.size() - 1, in.line_number()});
    };
    open_joint(-1);
    while (!stack.empty()) {
        const int current = stack.back().joint;
        t = in.token();
        if (t.empty())
            in.fail("file ends inside joint '" + skeleton.joints[size_t(current)].name + "' opened on line " +
                    std::to_string(stack.back().line) + " (expected '}')");
        if (t == "OFFSET") {
            read_offset(in, skeleton.joints[size_t(current)].offset, scale);
        } else if (t == "CHANNELS") {
            read_channels(in, skeleton.joints[size_t(current)], current == 0);
        } else if (t == "JOINT") {
            open_joint(current);
        } else if (t == "End") {
            in.expect("Site", "after 'End'");
            in.expect("{", "after 'End Site'");
            in.expect("OFFSET", "in End Site");
            Joint& j = skeleton.joints[size_t(current)];
            read_offset(in, j.end_site, scale);
            j.has_end_site = true;
            in.expect("}", "closing End Site");
        } else if (t == "}") {
            stack.pop_back();
        } else if (t == "MOTION" || t == "ROOT") {
            in.fail("'" + std::string(t) + "' inside joint '" + skeleton.joints[size_t(current)].name + "' opened on line " +
                    std::to_string(stack.back().line) + ": a '}' is missing (expected '}')");
        } else {
            in.fail("unexpected '" + std::string(t) + "' in joint '" + skeleton.joints[size_t(current)].name +
                    "' (expected OFFSET, CHANNELS, JOINT, End Site or '}')");
        }
    }
}

// Per joint, where its channels start in a frame row.
struct Layout {
    std::vector<int> first_channel;
    int width = 0;
};

Layout make_layout(const Skeleton& s) {
    Layout l;
    for (const Joint& j : s.joints) {
        l.first_channel.push_back(l.width);
        l.width += int(j.channels.size());
    }
    return l;
}

// Rotation about one axis by `radians`, as a quaternion.
glm::dquat axis_rotation(int axis, double radians) {
    double h = 0.5 * radians;
    glm::dquat q(std::cos(h), 0, 0, 0);
    q[axis] = std::sin(h);  // glm::qua indexes x, y, z, w
    return q;
}

} // namespace

glm::dquat rotation_from_channels(const std::vector<Channel>& channels, const double* degrees) {
    glm::dquat q(1, 0, 0, 0);
    for (size_t i = 0; i < channels.size(); ++i)
        if (is_rotation(channels[i])) q = q * axis_rotation(axis_of(channels[i]), degrees[i] * kDeg);
    return q;
}

void channels_from_rotation(const std::vector<Channel>& channels, const glm::dquat& q, double* out) {
    // The rotation axes in channel order; missing axes are appended (and their angle dropped).
    int order[3];
    int n = 0;
    int slot[3] = {-1, -1, -1};
    for (size_t i = 0; i < channels.size(); ++i) {
        out[i] = 0;
        if (is_rotation(channels[i])) { slot[n] = int(i); order[n++] = axis_of(channels[i]); }
    }
    if (n == 0) return;
    for (int a = 0; a < 3 && n < 3; ++a) {
        bool used = false;
        for (int k = 0; k < n; ++k) used |= order[k] == a;
        if (!used) order[n++] = a;
    }
    const glm::dmat3 m = glm::mat3_cast(glm::normalize(q));  // m[column][row]
    auto M = [&](int r, int c) { return m[c][r]; };
    const int i = order[0], j = order[1], k = order[2];
    // s = +1 for the cyclic orders (XYZ, YZX, ZXY), -1 for the others: e_i x e_j = s e_k.
    const double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
    // R = Ri(a) Rj(b) Rk(c): M[i][k] = s sin b, M[j][k] = -s sin a cos b, M[k][k] = cos a cos b,
    // M[i][j] = -s cos b sin c, M[i][i] = cos b cos c.
    double sb = std::clamp(s * M(i, k), -1.0, 1.0);
    double b = std::asin(sb), a, c;
    if (std::abs(sb) < 1 - 1e-12) {
        a = std::atan2(-s * M(j, k), M(k, k));
        c = std::atan2(-s * M(i, j), M(i, i));
    } else {  // gimbal lock: put all of the free angle into a (then M e_j = Ri(a) e_j)
        a = std::atan2(s * M(k, j), M(j, j));
        c = 0;
    }
    const double angles[3] = {a, b, c};
    for (int x = 0; x < 3; ++x)
        if (slot[x] >= 0) out[slot[x]] = angles[x] / kDeg;
}

Motion parse_bvh(std::string_view text, std::string_view name, const BvhOptions& options) {
    if (!(options.scale > 0) || !std::isfinite(options.scale))
        throw Error(std::string(name) + ": BVH scale " + std::to_string(options.scale) + " (expected a positive number)");
    Cursor in(text, name);
    Motion motion;
    motion.source = std::string(name);
    read_hierarchy(in, motion.skeleton, options.scale);
    const Layout layout = make_layout(motion.skeleton);
    if (layout.width == 0) in.fail("the skeleton has no channels (expected CHANNELS on at least the root)");

    in.expect("MOTION", "after the hierarchy");
    in.expect("Frames:", "after MOTION");
    double frames = in.number("a frame count");
    // A frame row holds `width` numbers of at least one character and a separator each.
    const double most = double(in.remaining()) / (2.0 * layout.width) + 1;
    if (frames != std::floor(frames) || frames < 0)
        in.fail("frame count " + std::string(std::to_string(frames)) + " (expected a whole number >= 0)");
    if (frames > double(options.max_frames) || frames > most)
        in.fail("frame count " + std::to_string((long long)std::min(frames, 9e18)) + " is more than the file can hold (" +
                std::to_string((long long)most) + " rows of " + std::to_string(layout.width) + " channels at most)");
    in.finish_line();
    std::string_view line;
    // "Frame Time:" as two tokens on one line; skip blank lines before it.
    for (;;) {
        if (!in.line(line)) in.fail("file ends before 'Frame Time:' (expected 'Frame Time: seconds')");
        size_t p = line.find_first_not_of(" \t\r");
        if (p != std::string_view::npos) { line = line.substr(p); break; }
    }
    {
        Cursor header(line, name);
        std::string_view a = header.token(), b = header.token();
        if (a != "Frame" || b != "Time:") in.fail("'" + std::string(line.substr(0, 40)) + "' (expected 'Frame Time: seconds')");
        double ft = header.number("the frame time in seconds");
        if (!(ft > 0) || ft > 10) in.fail("frame time " + std::to_string(ft) + " (expected seconds between 0 and 10)");
        if (!header.token().empty()) in.fail("extra text after the frame time (expected one number)");
        motion.frame_time = ft;
    }

    const int nframes = int(frames);
    const int width = layout.width;
    const int joints = motion.skeleton.size();
    motion.resize(nframes);
    std::vector<double> row(static_cast<size_t>(width));
    const glm::dvec3 root_scale(options.scale);
    int f = 0;
    while (f < nframes) {
        if (!in.line(line)) in.fail("file ends after " + std::to_string(f) + " of " + std::to_string(nframes) + " frames (expected " + std::to_string(nframes) + " frame rows)");
        const char* p = line.data();
        const char* end = p + line.size();
        int n = 0;
        for (;;) {
            while (p < end && is_space(*p)) ++p;
            if (p == end) break;
            const char* start = p;
            while (p < end && !is_space(*p)) ++p;
            if (n == width)
                in.fail("frame " + std::to_string(f + 1) + " has more than " + std::to_string(width) + " values (expected " + std::to_string(width) + ")");
            row[size_t(n++)] = in.parse_number(std::string_view(start, size_t(p - start)), "a channel value");
        }
        if (n == 0) continue;  // blank line
        if (n < width)
            in.fail("frame " + std::to_string(f + 1) + " has " + std::to_string(n) + " values (expected " + std::to_string(width) + ")");
        for (int j = 0; j < joints; ++j) {
            const Joint& joint = motion.skeleton.joints[size_t(j)];
            const double* v = row.data() + layout.first_channel[size_t(j)];
            glm::dquat q(1, 0, 0, 0);
            for (size_t c = 0; c < joint.channels.size(); ++c) {
                Channel ch = joint.channels[c];
                if (is_rotation(ch)) q = q * axis_rotation(axis_of(ch), v[c] * kDeg);
                else motion.root_positions[size_t(f)][axis_of(ch)] = v[c];
            }
            motion.rotation(f, j) = q;
        }
        motion.root_positions[size_t(f)] *= root_scale;
        ++f;
    }
    while (in.line(line))
        if (line.find_first_not_of(" \t\r") != std::string_view::npos)
            in.fail("more frame rows than 'Frames: " + std::to_string(nframes) + "' says (expected the end of the file)");

    motion.tpose_first_frame = detect_tpose_first_frame(motion);
    if (motion.tpose_first_frame && options.drop_tpose) {
        motion.root_positions.erase(motion.root_positions.begin());
        motion.rotations.erase(motion.rotations.begin(), motion.rotations.begin() + joints);
    }
    return motion;
}

Motion read_bvh(const std::string& path, const BvhOptions& options) {
    return parse_bvh(read_file(path), path, options);
}

bool detect_tpose_first_frame(const Motion& m) {
    if (m.frames() < 2 || m.joints() < 2) return false;
    auto max_angle = [&](int f) {
        double worst = 0;
        for (int j = 1; j < m.joints(); ++j)
            worst = std::max(worst, 2 * std::acos(std::min(1.0, std::abs(m.rotation(f, j).w))));
        return worst;
    };
    return max_angle(0) < 3 * kDeg && max_angle(1) > 10 * kDeg;
}

namespace {
void append_number(std::string& out, double v, int decimals) {
    char buf[400];
    if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0;  // no "-0.000000"
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    out.append(buf, r.ptr);
}
void append_vec(std::string& out, const glm::dvec3& v) {
    for (int i = 0; i < 3; ++i) { out += ' '; append_number(out, v[i], 6); }
}
} // namespace

namespace {

// The hierarchy and the MOTION header, up to the first frame.
std::string bvh_header(const Motion& motion) {
    const Skeleton& s = motion.skeleton;
    if (s.joints.empty()) throw Error("format_bvh: the motion has no skeleton");
    std::string out = "HIERARCHY\n";
    // Children of each joint, to close braces in order.
    std::vector<int> depth(size_t(s.size()), 0);
    std::vector<int> open;  // joints whose brace is open
    auto indent = [&](int d) { out.append(size_t(2 * d), ' '); };
    for (int j = 0; j < s.size(); ++j) {
        const Joint& joint = s.joints[size_t(j)];
        while (!open.empty() && open.back() != joint.parent) {
            const int c = open.back();
            open.pop_back();
            indent(depth[size_t(c)]);
            out += "}\n";
        }
        depth[size_t(j)] = int(open.size());
        indent(depth[size_t(j)]);
        out += joint.parent < 0 ? "ROOT " : "JOINT ";
        out += joint.name;
        out += '\n';
        indent(depth[size_t(j)]);
        out += "{\n";
        indent(depth[size_t(j)] + 1);
        out += "OFFSET";
        append_vec(out, joint.offset);
        out += '\n';
        indent(depth[size_t(j)] + 1);
        out += "CHANNELS " + std::to_string(joint.channels.size());
        for (Channel c : joint.channels) { out += ' '; out += channel_name(c); }
        out += '\n';
        if (joint.has_end_site) {
            const int d = depth[size_t(j)] + 1;
            indent(d); out += "End Site\n";
            indent(d); out += "{\n";
            indent(d + 1); out += "OFFSET"; append_vec(out, joint.end_site); out += '\n';
            indent(d); out += "}\n";
        }
        open.push_back(j);
    }
    while (!open.empty()) {
        indent(depth[size_t(open.back())]);
        out += "}\n";
        open.pop_back();
    }
    out += "MOTION\nFrames: " + std::to_string(motion.frames()) + "\nFrame Time: ";
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, motion.frame_time, std::chars_format::general, 9);
    out.append(buf, r.ptr);
    out += '\n';
    return out;
}

// Frame f's line: every joint's channels in the hierarchy's order.
void append_frame(std::string& out, const Motion& motion, int f, int decimals) {
    const Skeleton& s = motion.skeleton;
    double values[6];
    bool first = true;
    for (int j = 0; j < s.size(); ++j) {
        const Joint& joint = s.joints[size_t(j)];
        channels_from_rotation(joint.channels, motion.rotation(f, j), values);
        for (size_t c = 0; c < joint.channels.size(); ++c) {
            double v = is_rotation(joint.channels[c]) ? values[c] : motion.root_positions[size_t(f)][axis_of(joint.channels[c])];
            if (!first) out += ' ';
            first = false;
            append_number(out, v, decimals);
        }
    }
    out += '\n';
}

} // namespace

std::string format_bvh(const Motion& motion, int decimals) {
    decimals = std::clamp(decimals, 0, 9);
    std::string out = bvh_header(motion);
    for (int f = 0; f < motion.frames(); ++f) append_frame(out, motion, f, decimals);
    return out;
}

void write_bvh(const std::string& path, const Motion& motion, int decimals) {
    decimals = std::clamp(decimals, 0, 9);
    AtomicFile file(path);
    std::string out = bvh_header(motion);
    // Frames go out about a megabyte at a time: a two-hour dance is never one string in memory.
    for (int f = 0; f < motion.frames(); ++f) {
        append_frame(out, motion, f, decimals);
        if (out.size() >= (size_t(1) << 20)) {
            file.write(out);
            out.clear();
        }
    }
    file.write(out);
    file.commit();
}

} // namespace duet
