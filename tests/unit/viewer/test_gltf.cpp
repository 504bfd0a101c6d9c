// The duet as a .glb (gltf_export.h), read back with tinygltf's own loader.
#include <doctest/doctest.h>

#include "gltf_duet.h"
#include "test_support.h"

#include "duet/body_mesh.h"
#include "duet/error.h"
#include "duet/files.h"

#include <tiny_gltf.h>

#include <filesystem>

using namespace duet;
using namespace duet::viewer;

namespace {

// Three seconds of the two mannequins.
struct Duet : MannequinDuet {
    Duet() : MannequinDuet(3) {}
};

tinygltf::Model parse(const std::string& bytes) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    const bool ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                unsigned(bytes.size()));
    INFO(err);
    REQUIRE(ok);
    CHECK(warn.empty());
    return model;
}

template <class T>
const T* data_of(const tinygltf::Model& m, int accessor) {
    const tinygltf::Accessor& a = m.accessors[size_t(accessor)];
    const tinygltf::BufferView& v = m.bufferViews[size_t(a.bufferView)];
    return reinterpret_cast<const T*>(m.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset);
}

} // namespace

TEST_CASE("the .glb holds two skinned bodies on their skeletons, in their colours, and one animation") {
    Duet d;
    GltfSummary s;
    const std::string bytes = encode_glb(d.dancers(), "duet.glb", &s);
    CHECK(bytes.substr(0, 4) == "glTF");
    CHECK(s.bytes == bytes.size());
    CHECK(s.skins == 2);
    CHECK(s.joints == 2 * d.leader.joints());
    CHECK(s.frames == d.leader.frames());
    CHECK(s.seconds == doctest::Approx(3));
    const tinygltf::Model m = parse(bytes);
    REQUIRE(m.skins.size() == 2);
    REQUIRE(m.meshes.size() == 2);
    REQUIRE(m.animations.size() == 1);
    for (int k = 0; k < 2; ++k) {
        const tinygltf::Skin& skin = m.skins[size_t(k)];
        CHECK(int(skin.joints.size()) == d.leader.joints());
        CHECK(m.nodes[size_t(skin.joints[0])].name == (k == 0 ? "leader:Hips" : "partner:Hips"));
        CHECK(m.nodes[size_t(skin.skeleton)].name == m.nodes[size_t(skin.joints[0])].name);
        const tinygltf::Primitive& prim = m.meshes[size_t(k)].primitives.at(0);
        for (const char* attr : {"POSITION", "NORMAL", "JOINTS_0", "WEIGHTS_0"}) CHECK(prim.attributes.count(attr) == 1);
        const auto& colour = m.materials[size_t(prim.material)].pbrMetallicRoughness.baseColorFactor;
        CHECK(colour[0] == doctest::Approx(d.dancers()[size_t(k)].colour.r));
        CHECK(colour[2] == doctest::Approx(d.dancers()[size_t(k)].colour.b));
    }
    // A joint's node sits at its offset in metres; the mesh in metres too (a person's height).
    CHECK(m.nodes[size_t(m.skins[0].joints[3])].translation[1] == doctest::Approx(-0.42));
    const auto& pos = m.accessors[size_t(m.meshes[0].primitives[0].attributes.at("POSITION"))];
    CHECK(pos.maxValues[1] - pos.minValues[1] == doctest::Approx(1.7).epsilon(0.05));
    // Per dancer a rotation channel per joint and the root's translation, all frames.
    const tinygltf::Animation& a = m.animations[0];
    CHECK(a.channels.size() == size_t(2 * (d.leader.joints() + 1)));
    const tinygltf::Accessor& times = m.accessors[size_t(a.samplers[0].input)];
    CHECK(int(times.count) == d.leader.frames());
    CHECK(times.maxValues[0] == doctest::Approx(3));
}

TEST_CASE("the animation's root path and rotations are the motion's") {
    Duet d;
    const tinygltf::Model m = parse(encode_glb(d.dancers(), "duet.glb"));
    const tinygltf::Animation& a = m.animations[0];
    const int frame = 77;
    for (const auto& c : a.channels) {
        const tinygltf::AnimationSampler& sampler = a.samplers[size_t(c.sampler)];
        const bool partner = c.target_node >= m.skins[1].joints[0];
        const Motion& motion = partner ? d.partner : d.leader;
        const int joint = c.target_node - (partner ? m.skins[1].joints[0] : m.skins[0].joints[0]);
        if (c.target_path == "translation") {
            CHECK(joint == 0);
            const float* p = data_of<float>(m, sampler.output) + 3 * frame;
            CHECK(p[0] == doctest::Approx(motion.root_positions[frame].x / 100));
            CHECK(p[1] == doctest::Approx(motion.root_positions[frame].y / 100));
        } else {
            CHECK(c.target_path == "rotation");
            const float* q = data_of<float>(m, sampler.output) + 4 * frame;
            const glm::dquat want = motion.rotation(frame, joint);
            CHECK(std::abs(q[0] * want.x + q[1] * want.y + q[2] * want.z + q[3] * want.w) == doctest::Approx(1).epsilon(1e-5));
        }
    }
}

TEST_CASE("same motions, same bytes") {
    Duet d;
    CHECK(encode_glb(d.dancers(), "a.glb") == encode_glb(d.dancers(), "b.glb"));
}

TEST_CASE("bad input: no dancers, a motion without frames, an unwritable path, over an input") {
    Duet d;
    CHECK_THROWS_WITH_AS(encode_glb({}, "out/duet.glb"), doctest::Contains("out/duet.glb: no dancers"), Error);
    Motion empty = d.leader;
    empty.resize(0);
    std::vector<GltfDancer> bad = {{"partner", &empty, {1, 1, 1}}};
    CHECK_THROWS_WITH_AS(encode_glb(bad, "out/duet.glb"), "out/duet.glb: the partner's motion has no frames (expected at least one)", Error);
    const std::string dir = test::temp_dir("gltf");
    CHECK_THROWS_WITH_AS(save_glb(dir + "/no/such/folder/duet.glb", d.dancers()), doctest::Contains("cannot write"), Error);
    CHECK(!std::filesystem::exists(dir + "/no"));
    const std::string input = dir + "/input.glb";
    write_file_atomic(input, "x");
    (void)read_file(input);
    CHECK_THROWS_WITH_AS(save_glb(input, d.dancers()), doctest::Contains("refusing to write over an input"), Error);
    const GltfSummary s = save_glb(dir + "/duet.glb", d.dancers());
    CHECK(std::filesystem::file_size(dir + "/duet.glb") == s.bytes);
}
