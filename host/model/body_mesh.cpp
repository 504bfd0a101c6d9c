// The dancers' body (duet/body_mesh.h): capsules blended by a smooth union, polygonized by surface
// nets, skinned with smooth weights.
#include "duet/body_mesh.h"

#include "duet/error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace duet {

float bone_radius(std::string_view n) {
    auto has = [&](std::string_view s) { return n.find(s) != std::string_view::npos; };
    auto ends = [&](std::string_view s) { return n.size() >= s.size() && n.substr(n.size() - s.size()) == s; };
    if (has("HipJoint") || n == "Hips") return 8.0f;
    if (has("UpLeg")) return 7.0f;
    if (ends("Leg")) return 5.5f;
    if (has("Foot")) return 4.5f;
    if (has("Toe")) return 3.5f;
    if (has("LowerBack") || has("Spine")) return 11.0f;
    if (has("Neck")) return 5.5f;
    if (has("Head")) return 9.0f;
    if (has("Shoulder")) return 5.5f;
    if (has("ForeArm")) return 3.8f;
    if (ends("Arm")) return 4.6f;
    if (has("Hand") || has("Finger") || has("Thumb") || has("Wrist")) return 2.8f;
    return 4.0f;
}

namespace {

// One capsule of the body at rest, carried by one joint (whose frame moves it).
struct Segment {
    glm::dvec3 a, b;
    double radius;
    int joint;
};

// The bones as the viewer drew them: parent to child with the parent's radius, End Sites
// thinner, the head a ball over its End Site.
std::vector<Segment> rest_segments(const Skeleton& sk, const WorldPose& rest) {
    std::vector<Segment> out;
    for (int j = 0; j < sk.size(); ++j) {
        const Joint& joint = sk.joints[size_t(j)];
        const glm::dvec3 at = rest.positions[size_t(j)];
        if (joint.parent >= 0) {
            const glm::dvec3 from = rest.positions[size_t(joint.parent)];
            if (glm::length(at - from) > 0.5)
                out.push_back({from, at, bone_radius(sk.joints[size_t(joint.parent)].name), joint.parent});
        }
        if (joint.has_end_site) {
            const glm::dvec3 end = end_site_position(sk, rest, j);
            if (joint.name.find("Head") != std::string::npos) {
                out.push_back({(at + end) * 0.5, (at + end) * 0.5, 10.0, j});
            } else if (glm::length(end - at) > 0.5) {
                out.push_back({at, end, std::min(double(bone_radius(joint.name)), 3.0), j});
            }
        }
    }
    if (out.empty())  // a skeleton of points only: a ball on each joint
        for (int j = 0; j < sk.size(); ++j)
            out.push_back({rest.positions[size_t(j)], rest.positions[size_t(j)], bone_radius(sk.joints[size_t(j)].name), j});
    return out;
}

double segment_distance(const glm::dvec3& p, const Segment& s) {
    const glm::dvec3 ab = s.b - s.a;
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(glm::dot(p - s.a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (s.a + t * ab));
}

// The polynomial smooth minimum: min(a, b) rounded over a reach of k.
double smooth_min(double a, double b, double k) {
    const double h = std::max(k - std::abs(a - b), 0.0) / k;
    return std::min(a, b) - h * h * k * 0.25;
}

struct Field {
    const std::vector<Segment>& segments;
    double blend;
    double operator()(const glm::dvec3& p) const {
        double f = std::numeric_limits<double>::max();
        for (const Segment& s : segments) f = smooth_min(f, segment_distance(p, s) - s.radius, blend);
        return f;
    }
    glm::dvec3 gradient(const glm::dvec3& p, double h) const {
        const glm::dvec3 g((*this)(p + glm::dvec3(h, 0, 0)) - (*this)(p - glm::dvec3(h, 0, 0)),
                           (*this)(p + glm::dvec3(0, h, 0)) - (*this)(p - glm::dvec3(0, h, 0)),
                           (*this)(p + glm::dvec3(0, 0, h)) - (*this)(p - glm::dvec3(0, 0, h)));
        const double l = glm::length(g);
        return l > 0 ? g / l : glm::dvec3(0, 1, 0);
    }
};

struct Grid {
    glm::dvec3 origin;
    double cell;
    int n[3];
    std::vector<double> value;  // at the nodes, x fastest
    size_t at(int i, int j, int k) const { return size_t(i) + size_t(n[0]) * (size_t(j) + size_t(n[1]) * size_t(k)); }
    glm::dvec3 node(int i, int j, int k) const { return origin + cell * glm::dvec3(i, j, k); }
};

// The field on a grid around the segments. Each segment writes only the nodes near it; the rest
// keep `margin`, which is outside and far enough that every node next to the surface is exact.
Grid sample_field(const std::vector<Segment>& segments, const BodyMeshOptions& o) {
    const double margin = o.blend + 3 * o.cell;
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (const Segment& s : segments) {
        lo = glm::min(lo, glm::min(s.a, s.b) - s.radius);
        hi = glm::max(hi, glm::max(s.a, s.b) + s.radius);
    }
    Grid g;
    g.cell = o.cell;
    g.origin = lo - margin;
    for (int a = 0; a < 3; ++a) g.n[a] = int(std::ceil((hi[a] - lo[a] + 2 * margin) / o.cell)) + 1;
    g.value.assign(size_t(g.n[0]) * size_t(g.n[1]) * size_t(g.n[2]), margin);
    std::vector<bool> touched(g.value.size(), false);
    for (const Segment& s : segments) {
        const glm::dvec3 a = glm::min(s.a, s.b) - s.radius - margin, b = glm::max(s.a, s.b) + s.radius + margin;
        int from[3], to[3];
        for (int ax = 0; ax < 3; ++ax) {
            from[ax] = std::max(0, int(std::floor((a[ax] - g.origin[ax]) / g.cell)));
            to[ax] = std::min(g.n[ax] - 1, int(std::ceil((b[ax] - g.origin[ax]) / g.cell)));
        }
        for (int k = from[2]; k <= to[2]; ++k)
            for (int j = from[1]; j <= to[1]; ++j)
                for (int i = from[0]; i <= to[0]; ++i) {
                    const size_t at = g.at(i, j, k);
                    const double d = segment_distance(g.node(i, j, k), s) - s.radius;
                    g.value[at] = touched[at] ? smooth_min(g.value[at], d, o.blend) : std::min(d, margin);
                    touched[at] = true;
                }
    }
    return g;
}

// Surface nets: a vertex in every cell the surface crosses (the mean of its edges' crossings,
// projected onto the surface), a quad around every grid edge the surface crosses.
void polygonize(const Grid& g, const Field& field, BodyMesh& m) {
    const int cx = g.n[0] - 1, cy = g.n[1] - 1, cz = g.n[2] - 1;
    std::vector<int32_t> cell_vertex(size_t(cx) * size_t(cy) * size_t(cz), -1);
    auto cell_at = [&](int i, int j, int k) { return size_t(i) + size_t(cx) * (size_t(j) + size_t(cy) * size_t(k)); };
    static constexpr int kEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                          {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    for (int k = 0; k < cz; ++k)
        for (int j = 0; j < cy; ++j)
            for (int i = 0; i < cx; ++i) {
                double v[8];
                int inside = 0;
                for (int c = 0; c < 8; ++c) {
                    v[c] = g.value[g.at(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1))];
                    inside += v[c] < 0;
                }
                if (inside == 0 || inside == 8) continue;
                glm::dvec3 sum(0.0);
                int crossings = 0;
                for (const auto& e : kEdges) {
                    if ((v[e[0]] < 0) == (v[e[1]] < 0)) continue;
                    const double t = v[e[0]] / (v[e[0]] - v[e[1]]);
                    const glm::dvec3 p0(e[0] & 1, e[0] >> 1 & 1, e[0] >> 2 & 1), p1(e[1] & 1, e[1] >> 1 & 1, e[1] >> 2 & 1);
                    sum += p0 + t * (p1 - p0);
                    ++crossings;
                }
                glm::dvec3 p = g.node(i, j, k) + g.cell * sum / double(crossings);
                for (int step = 0; step < 2; ++step) p -= field(p) * field.gradient(p, 0.1 * g.cell);
                cell_vertex[cell_at(i, j, k)] = int32_t(m.positions.size());
                m.positions.emplace_back(p);
                m.normals.emplace_back(field.gradient(p, 0.1 * g.cell));
            }
    // Edges along axis a from node (i,j,k): the four cells around it, counter-clockwise seen
    // from +a in the (u, v) = (a+1, a+2) plane; reversed when the surface faces -a.
    for (int k = 1; k < g.n[2] - 1; ++k)
        for (int j = 1; j < g.n[1] - 1; ++j)
            for (int i = 1; i < g.n[0] - 1; ++i) {
                const int idx[3] = {i, j, k};
                const double here = g.value[g.at(i, j, k)];
                for (int a = 0; a < 3; ++a) {
                    int nb[3] = {i, j, k};
                    ++nb[a];
                    if (nb[a] >= g.n[a] - 1) continue;
                    const double there = g.value[g.at(nb[0], nb[1], nb[2])];
                    if ((here < 0) == (there < 0)) continue;
                    const int u = (a + 1) % 3, w = (a + 2) % 3;
                    static constexpr int kQuad[4][2] = {{-1, -1}, {0, -1}, {0, 0}, {-1, 0}};
                    int32_t q[4];
                    for (int c = 0; c < 4; ++c) {
                        int cell[3] = {idx[0], idx[1], idx[2]};
                        cell[u] += kQuad[c][0];
                        cell[w] += kQuad[c][1];
                        q[c] = cell_vertex[cell_at(cell[0], cell[1], cell[2])];
                    }
                    if (here >= 0) std::swap(q[1], q[3]);
                    m.indices.insert(m.indices.end(), {uint32_t(q[0]), uint32_t(q[1]), uint32_t(q[2]),
                                                       uint32_t(q[0]), uint32_t(q[2]), uint32_t(q[3])});
                }
            }
}

// Smooth skin weights: each bone near the vertex weighs exp(-(d / falloff)²), d the distance
// to its capsule's surface, among the bones of the nearest one's joint and its neighbours.
void skin(const Skeleton& sk, const std::vector<Segment>& segments, const BodyMeshOptions& o, BodyMesh& m) {
    std::vector<int> parent(size_t(sk.size()));
    for (int j = 0; j < sk.size(); ++j) parent[size_t(j)] = sk.joints[size_t(j)].parent;
    std::vector<double> surface(segments.size()), per_joint(size_t(sk.size()));
    m.joints.resize(m.positions.size());
    m.weights.resize(m.positions.size());
    for (size_t v = 0; v < m.positions.size(); ++v) {
        const glm::dvec3 p(m.positions[v]);
        size_t nearest = 0;
        for (size_t s = 0; s < segments.size(); ++s) {
            surface[s] = std::abs(segment_distance(p, segments[s]) - segments[s].radius);
            if (surface[s] < surface[nearest]) nearest = s;
        }
        const int home = segments[nearest].joint;
        std::fill(per_joint.begin(), per_joint.end(), 0.0);
        for (size_t s = 0; s < segments.size(); ++s) {
            const int j = segments[s].joint;
            if (j != home && parent[size_t(j)] != home && parent[size_t(home)] != j) continue;
            const double d = surface[s] / o.falloff;
            per_joint[size_t(j)] = std::max(per_joint[size_t(j)], std::exp(-d * d));
        }
        per_joint[size_t(home)] = std::max(per_joint[size_t(home)], 1e-6);
        std::array<int, 4> best{-1, -1, -1, -1};
        for (int j = 0; j < sk.size(); ++j) {
            if (per_joint[size_t(j)] <= 0) continue;
            for (int slot = 0; slot < 4; ++slot) {
                if (best[size_t(slot)] < 0 || per_joint[size_t(j)] > per_joint[size_t(best[size_t(slot)])]) {
                    for (int later = 3; later > slot; --later) best[size_t(later)] = best[size_t(later - 1)];
                    best[size_t(slot)] = j;
                    break;
                }
            }
        }
        double total = 0;
        for (int b : best)
            if (b >= 0) total += per_joint[size_t(b)];
        for (int slot = 0; slot < 4; ++slot) {
            const int b = best[size_t(slot)];
            m.joints[v][size_t(slot)] = uint16_t(b >= 0 ? b : 0);
            m.weights[v][slot] = b >= 0 ? float(per_joint[size_t(b)] / total) : 0.0f;
        }
    }
}

} // namespace

BodyMesh make_body_mesh(const Skeleton& sk, const BodyMeshOptions& o) {
    if (sk.size() == 0) throw Error("body mesh: the skeleton has no joints (expected at least one)");
    if (sk.size() > 65535) throw Error("body mesh: the skeleton has " + std::to_string(sk.size()) + " joints (expected at most 65535)");
    LocalPose rest;
    rest.rotations.assign(size_t(sk.size()), glm::dquat(1, 0, 0, 0));
    const WorldPose pose = forward_kinematics(sk, rest);
    const std::vector<Segment> segments = rest_segments(sk, pose);
    BodyMesh m;
    m.rest_joints = pose.positions;
    const Field field{segments, o.blend};
    polygonize(sample_field(segments, o), field, m);
    skin(sk, segments, o, m);
    return m;
}

bool same_body(const Skeleton& a, const Skeleton& b) {
    if (a.size() != b.size()) return false;
    for (int j = 0; j < a.size(); ++j) {
        const Joint &x = a.joints[size_t(j)], &y = b.joints[size_t(j)];
        if (x.name != y.name || x.parent != y.parent || x.offset != y.offset || x.has_end_site != y.has_end_site ||
            (x.has_end_site && x.end_site != y.end_site))
            return false;
    }
    return true;
}

void pose_body(const BodyMesh& body, const WorldPose& pose, std::vector<glm::vec3>& positions,
               std::vector<glm::vec3>& normals) {
    const size_t n = body.positions.size(), joints = body.rest_joints.size();
    // Per joint: its rotation as a matrix and where the rest origin goes.
    std::vector<glm::mat3> rotation(joints, glm::mat3(1.0f));
    std::vector<glm::vec3> shift(joints, glm::vec3(0.0f));
    for (size_t j = 0; j < joints && j < pose.positions.size(); ++j) {
        rotation[j] = glm::mat3(glm::mat3_cast(glm::quat(pose.orientations[j])));
        shift[j] = glm::vec3(pose.positions[j]) - rotation[j] * glm::vec3(body.rest_joints[j]);
    }
    positions.resize(n);
    normals.resize(n);
    for (size_t v = 0; v < n; ++v) {
        glm::vec3 p(0.0f), nv(0.0f);
        for (int s = 0; s < 4; ++s) {
            const float w = body.weights[v][s];
            if (w == 0.0f) continue;
            const size_t j = body.joints[v][size_t(s)];
            p += w * (rotation[j] * body.positions[v] + shift[j]);
            nv += w * (rotation[j] * body.normals[v]);
        }
        positions[v] = p;
        const float l = glm::length(nv);
        normals[v] = l > 0 ? nv / l : body.normals[v];
    }
}

} // namespace duet
