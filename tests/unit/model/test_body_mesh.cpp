// The dancers' body (duet/body_mesh.h): one closed smooth mesh, skinned to its skeleton.
#include <doctest/doctest.h>

#include "duet/body_mesh.h"
#include "duet/builtin_skeleton.h"
#include "duet/error.h"

#include <cmath>
#include <map>
#include <numeric>
#include <utility>

using namespace duet;

namespace {

const BodyMesh& builtin_body() {
    static const BodyMesh body = make_body_mesh(builtin_skeleton());
    return body;
}

int find_root(std::vector<int>& parent, int i) {
    while (parent[size_t(i)] != i) i = parent[size_t(i)] = parent[size_t(parent[size_t(i)])];
    return i;
}

} // namespace

TEST_CASE("the body is one closed surface, consistently wound outwards") {
    const BodyMesh& b = builtin_body();
    REQUIRE(b.vertices() > 2000);
    REQUIRE(b.triangles() > 4000);
    // Each directed edge once, and its reverse once: closed, and every triangle wound the same way.
    std::map<std::pair<uint32_t, uint32_t>, int> edges;
    for (size_t t = 0; t < b.indices.size(); t += 3)
        for (int e = 0; e < 3; ++e) ++edges[{b.indices[t + size_t(e)], b.indices[t + size_t((e + 1) % 3)]}];
    int unmatched = 0;
    for (const auto& [e, n] : edges) unmatched += n != 1 || edges.count({e.second, e.first}) == 0;
    CHECK(unmatched == 0);
    // One piece: limbs blended into the body, no separate capsules.
    std::vector<int> parent(size_t(b.vertices()));
    std::iota(parent.begin(), parent.end(), 0);
    for (size_t t = 0; t < b.indices.size(); t += 3)
        for (int e = 1; e < 3; ++e) parent[size_t(find_root(parent, int(b.indices[t])))] = find_root(parent, int(b.indices[t + size_t(e)]));
    int pieces = 0;
    for (int v = 0; v < b.vertices(); ++v) pieces += find_root(parent, v) == v;
    CHECK(pieces == 1);
    // Outward winding gives a positive volume (divergence theorem): a person's, 40-90 litres.
    double volume = 0;
    for (size_t t = 0; t < b.indices.size(); t += 3) {
        const glm::dvec3 a(b.positions[b.indices[t]]), c(b.positions[b.indices[t + 1]]), d(b.positions[b.indices[t + 2]]);
        volume += glm::dot(a, glm::cross(c, d)) / 6.0;
    }
    CHECK(volume / 1000 > 40);
    CHECK(volume / 1000 < 90);
}

TEST_CASE("the body wraps its skeleton: head to soles, hand to hand, normals outwards") {
    const BodyMesh& b = builtin_body();
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const glm::vec3& p : b.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    // Rest pose: the hips at the origin, the soles about the standing height below, the head's
    // ball (10 cm) centred 5 cm above the head joint at 54 cm, arms out to the fingertips at 83 cm.
    CHECK(lo.y == doctest::Approx(-builtin::kStandingHips).epsilon(0.03));
    CHECK(hi.y == doctest::Approx(54 + 5 + 10).epsilon(0.03));
    CHECK(hi.x == doctest::Approx(83 + 3).epsilon(0.03));
    CHECK(lo.x == doctest::Approx(-83 - 3).epsilon(0.03));
    int outward = 0;
    for (int v = 0; v < b.vertices(); ++v) {
        const glm::vec3 p = b.positions[size_t(v)], n = b.normals[size_t(v)];
        CHECK(std::abs(glm::length(n) - 1) < 1e-3f);
        // On a torso or limb the normal leaves the body's midline.
        outward += glm::dot(n, glm::vec3(p.x, 0, p.z)) > 0 || std::abs(p.x) > 15 || p.y < -20 || p.y > 40;
    }
    CHECK(outward > b.vertices() * 99 / 100);
}

TEST_CASE("skin weights: at most four joints, summing to one, blended at the elbow") {
    const Skeleton sk = builtin_skeleton();
    const BodyMesh& b = builtin_body();
    const int upper = sk.index("LeftArm"), fore = sk.index("LeftForeArm");
    const double elbow_x = b.rest_joints[size_t(fore)].x;
    int blended = 0;
    for (int v = 0; v < b.vertices(); ++v) {
        float sum = 0;
        for (int k = 0; k < 4; ++k) {
            CHECK(b.joints[size_t(v)][size_t(k)] < sk.size());
            sum += b.weights[size_t(v)][k];
            if (k) CHECK(b.weights[size_t(v)][k] <= b.weights[size_t(v)][k - 1]);
        }
        CHECK(sum == doctest::Approx(1).epsilon(1e-5));
        // At the elbow both arm bones move the skin.
        const glm::vec3 p = b.positions[size_t(v)];
        if (std::abs(p.x - elbow_x) < 1 && p.y > 0) {
            float w_upper = 0, w_fore = 0;
            for (int k = 0; k < 4; ++k) {
                if (b.joints[size_t(v)][size_t(k)] == upper) w_upper = b.weights[size_t(v)][k];
                if (b.joints[size_t(v)][size_t(k)] == fore) w_fore = b.weights[size_t(v)][k];
            }
            blended += w_upper > 0.2f && w_fore > 0.2f;
        }
    }
    CHECK(blended > 10);
}

TEST_CASE("posing: the rest pose gives the mesh back, a bent elbow moves the hand only") {
    const Skeleton sk = builtin_skeleton();
    const BodyMesh& b = builtin_body();
    LocalPose rest;
    rest.rotations.assign(size_t(sk.size()), glm::dquat(1, 0, 0, 0));
    std::vector<glm::vec3> p, n;
    pose_body(b, forward_kinematics(sk, rest), p, n);
    REQUIRE(p.size() == b.positions.size());
    for (size_t v = 0; v < p.size(); ++v) CHECK(glm::length(p[v] - b.positions[v]) < 1e-3f);

    LocalPose bent = rest;
    const int fore = sk.index("LeftForeArm");
    bent.rotations[size_t(fore)] = glm::angleAxis(1.5707963, glm::dvec3(0, 1, 0));
    const WorldPose pose = forward_kinematics(sk, bent);
    pose_body(b, pose, p, n);
    const glm::vec3 elbow(b.rest_joints[size_t(fore)]);
    for (size_t v = 0; v < p.size(); ++v) {
        const glm::vec3 r = b.positions[v];
        if (r.x < 0) CHECK(glm::length(p[v] - r) < 1e-3f);        // the right side stays
        if (r.x > elbow.x + 15) {                                   // the left forearm and hand turn
            CHECK(glm::length(p[v] - r) > 10);
            CHECK(std::abs(glm::length(p[v] - elbow) - glm::length(r - elbow)) < 0.5f);
        }
    }
}

TEST_CASE("the same skeleton gives the same body; no joints is an error") {
    const BodyMesh again = make_body_mesh(builtin_skeleton());
    CHECK(again.positions == builtin_body().positions);
    CHECK(again.indices == builtin_body().indices);
    CHECK_THROWS_WITH_AS(make_body_mesh(Skeleton{}), doctest::Contains("no joints"), Error);
}

TEST_CASE("bone radii follow the CMU joint names") {
    CHECK(bone_radius("LeftUpLeg") > bone_radius("LeftLeg"));
    CHECK(bone_radius("Spine1") > bone_radius("LeftArm"));
    CHECK(bone_radius("LeftArm") > bone_radius("LeftForeArm"));
    CHECK(bone_radius("Unknown") == doctest::Approx(4));
}
