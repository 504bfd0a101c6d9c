// The duet as a .glb (gltf_export.h), through tinygltf's model and binary writer.
#include "gltf_export.h"

#include "duet/body_mesh.h"
#include "duet/error.h"
#include "duet/files.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <map>
#include <sstream>

namespace duet::viewer {

namespace {

constexpr double kMetres = 0.01;  // duet's centimetres to glTF's metres

// The one buffer of the file and its views: each accessor its own view, 4-byte aligned.
struct Builder {
    tinygltf::Model model;

    template <class T>
    int view(const std::vector<T>& data, int target) {
        auto& bytes = model.buffers[0].data;
        while (bytes.size() % 4) bytes.push_back(0);
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = bytes.size();
        v.byteLength = data.size() * sizeof(T);
        v.target = target;
        const auto* from = reinterpret_cast<const unsigned char*>(data.data());
        bytes.insert(bytes.end(), from, from + v.byteLength);
        model.bufferViews.push_back(std::move(v));
        return int(model.bufferViews.size() - 1);
    }

    template <class T>
    int accessor(const std::vector<T>& data, int component, int type, size_t count, int target = 0,
                 std::vector<double> min = {}, std::vector<double> max = {}) {
        tinygltf::Accessor a;
        a.bufferView = view(data, target);
        a.componentType = component;
        a.type = type;
        a.count = count;
        a.minValues = std::move(min);
        a.maxValues = std::move(max);
        model.accessors.push_back(std::move(a));
        return int(model.accessors.size() - 1);
    }
};

void check(const GltfDancer& d, const std::string& what) {
    if (!d.motion) throw Error(what + ": the " + d.name + " has no motion (expected a duet.Motion)");
    if (d.motion->joints() == 0) throw Error(what + ": the " + d.name + "'s motion has no joints (expected a skeleton)");
    if (d.motion->frames() == 0) throw Error(what + ": the " + d.name + "'s motion has no frames (expected at least one)");
}

std::vector<double> vec_of(const glm::dvec3& v) { return {v.x * kMetres, v.y * kMetres, v.z * kMetres}; }

// A body's data in the buffer: its vertex attributes, triangles and inverse bind matrices. Two
// dancers on the same skeleton share them (duet/body_mesh.h's same_body).
struct BodyData {
    const Skeleton* skeleton = nullptr;
    std::map<std::string, int> attributes;
    int indices = -1, inverse_binds = -1;
    int vertices = 0, triangles = 0;
};

BodyData add_body_data(Builder& b, const Skeleton& sk) {
    const BodyMesh body = make_body_mesh(sk);
    const size_t n = size_t(body.vertices());
    std::vector<float> positions, normals, weights;
    std::vector<uint16_t> joints;
    positions.reserve(n * 3);
    normals.reserve(n * 3);
    weights.reserve(n * 4);
    joints.reserve(n * 4);
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (size_t v = 0; v < n; ++v) {
        const glm::vec3 p = body.positions[v] * float(kMetres), nv = body.normals[v];
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
        positions.insert(positions.end(), {p.x, p.y, p.z});
        normals.insert(normals.end(), {nv.x, nv.y, nv.z});
        for (int k = 0; k < 4; ++k) {
            joints.push_back(body.joints[v][size_t(k)]);
            weights.push_back(body.weights[v][k]);
        }
    }
    BodyData d;
    d.skeleton = &sk;
    d.attributes["POSITION"] = b.accessor(positions, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n,
                                          TINYGLTF_TARGET_ARRAY_BUFFER, {lo.x, lo.y, lo.z}, {hi.x, hi.y, hi.z});
    d.attributes["NORMAL"] = b.accessor(normals, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n, TINYGLTF_TARGET_ARRAY_BUFFER);
    d.attributes["JOINTS_0"] = b.accessor(joints, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, n, TINYGLTF_TARGET_ARRAY_BUFFER);
    d.attributes["WEIGHTS_0"] = b.accessor(weights, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, n, TINYGLTF_TARGET_ARRAY_BUFFER);
    d.indices = b.accessor(body.indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, body.indices.size(),
                           TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    // Rest orientations are all identity: each inverse bind matrix is a translation (column-major).
    std::vector<float> ibm;
    ibm.reserve(size_t(sk.size()) * 16);
    for (int j = 0; j < sk.size(); ++j) {
        const glm::dvec3 t = body.rest_joints[size_t(j)] * -kMetres;
        ibm.insert(ibm.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, float(t.x), float(t.y), float(t.z), 1});
    }
    d.inverse_binds = b.accessor(ibm, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, size_t(sk.size()));
    d.vertices = body.vertices();
    d.triangles = body.triangles();
    return d;
}

// The dancer's body: its material, mesh and skin over the body data, and the node that holds
// them; returns that node's index.
int add_body(Builder& b, const GltfDancer& d, const BodyData& data, int first_joint) {
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.attributes = data.attributes;
    prim.indices = data.indices;

    tinygltf::Material mat;
    mat.name = d.name;
    mat.pbrMetallicRoughness.baseColorFactor = {d.colour.r, d.colour.g, d.colour.b, 1.0};
    mat.pbrMetallicRoughness.metallicFactor = 0.0;
    mat.pbrMetallicRoughness.roughnessFactor = 0.6;
    b.model.materials.push_back(std::move(mat));
    prim.material = int(b.model.materials.size() - 1);

    tinygltf::Mesh mesh;
    mesh.name = d.name + " body";
    mesh.primitives.push_back(std::move(prim));
    b.model.meshes.push_back(std::move(mesh));

    tinygltf::Skin skin;
    skin.name = d.name;
    for (int j = 0; j < d.motion->joints(); ++j) skin.joints.push_back(first_joint + j);
    skin.skeleton = first_joint;
    skin.inverseBindMatrices = data.inverse_binds;
    b.model.skins.push_back(std::move(skin));

    tinygltf::Node node;
    node.name = d.name + " body";
    node.mesh = int(b.model.meshes.size() - 1);
    node.skin = int(b.model.skins.size() - 1);
    b.model.nodes.push_back(std::move(node));
    return int(b.model.nodes.size() - 1);
}

// The joint nodes of one skeleton, in its order from `first`; children listed by their parents.
void add_joints(Builder& b, const GltfDancer& d) {
    const Skeleton& sk = d.motion->skeleton;
    const int first = int(b.model.nodes.size());
    for (const Joint& j : sk.joints) {
        tinygltf::Node node;
        node.name = d.name + ":" + j.name;
        node.translation = vec_of(j.offset);
        b.model.nodes.push_back(std::move(node));
    }
    for (int j = 0; j < sk.size(); ++j)
        if (sk.joints[size_t(j)].parent >= 0) b.model.nodes[size_t(first + sk.joints[size_t(j)].parent)].children.push_back(first + j);
}

// Every frame of the motion: the root's translation and every joint's rotation (signs kept
// continuous, so that interpolating between two frames never takes the long way round).
void add_motion(Builder& b, tinygltf::Animation& anim, const GltfDancer& d, int first_joint) {
    const Motion& m = *d.motion;
    const size_t frames = size_t(m.frames());
    std::vector<float> times(frames);
    for (size_t f = 0; f < frames; ++f) times[f] = float(double(f) * m.frame_time);
    const int input = b.accessor(times, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, frames, 0,
                                 {times.front()}, {times.back()});
    auto channel = [&](int output, int joint, const char* path) {
        tinygltf::AnimationSampler sampler;
        sampler.input = input;
        sampler.output = output;
        sampler.interpolation = "LINEAR";
        anim.samplers.push_back(std::move(sampler));
        tinygltf::AnimationChannel c;
        c.sampler = int(anim.samplers.size() - 1);
        c.target_node = first_joint + joint;
        c.target_path = path;
        anim.channels.push_back(std::move(c));
    };
    std::vector<float> root;
    root.reserve(frames * 3);
    const glm::dvec3 offset = m.skeleton.joints[0].offset;
    for (size_t f = 0; f < frames; ++f) {
        const glm::dvec3 p = (offset + m.root_positions[f]) * kMetres;
        root.insert(root.end(), {float(p.x), float(p.y), float(p.z)});
    }
    channel(b.accessor(root, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, frames), 0, "translation");
    std::vector<float> rot(frames * 4);
    for (int j = 0; j < m.joints(); ++j) {
        glm::dquat prev(1, 0, 0, 0);
        for (size_t f = 0; f < frames; ++f) {
            glm::dquat q = glm::normalize(m.rotation(int(f), j));
            if (glm::dot(q, prev) < 0) q = -q;
            prev = q;
            float* out = &rot[f * 4];
            out[0] = float(q.x), out[1] = float(q.y), out[2] = float(q.z), out[3] = float(q.w);
        }
        channel(b.accessor(rot, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, frames), j, "rotation");
    }
}

} // namespace

std::string encode_glb(const std::vector<GltfDancer>& dancers, const std::string& what, GltfSummary* summary) {
    if (dancers.empty()) throw Error(what + ": no dancers to export (expected a leader and/or a partner)");
    for (const GltfDancer& d : dancers) check(d, what);
    Builder b;
    b.model.asset.version = "2.0";
    b.model.asset.generator = "duet";
    b.model.buffers.emplace_back();
    // The animation is most of the file: reserve it, and about 1 MB for each body, at once
    // (growing a buffer of megabytes by doubling cost more than all the rest).
    size_t estimate = 0;
    for (const GltfDancer& d : dancers)
        estimate += (size_t(1) << 20) + size_t(d.motion->frames()) * (4 + 12 + 16 * size_t(d.motion->joints()));
    b.model.buffers[0].data.reserve(estimate);
    GltfSummary s;
    tinygltf::Scene scene;
    scene.name = "duet";
    tinygltf::Animation anim;
    anim.name = "duet";
    std::vector<BodyData> bodies;
    bodies.reserve(dancers.size());
    for (const GltfDancer& d : dancers) {
        // The dancer's node holds its skeleton, so that importers make one armature per dancer
        // (Blender's is the skeleton root's parent: the scene itself for a root joint).
        tinygltf::Node dancer;
        dancer.name = d.name;
        scene.nodes.push_back(int(b.model.nodes.size()));
        b.model.nodes.push_back(std::move(dancer));
        const int first_joint = int(b.model.nodes.size());
        b.model.nodes[size_t(first_joint - 1)].children.push_back(first_joint);
        add_joints(b, d);
        auto same = std::find_if(bodies.begin(), bodies.end(),
                                 [&](const BodyData& x) { return same_body(*x.skeleton, d.motion->skeleton); });
        if (same == bodies.end()) {
            bodies.push_back(add_body_data(b, d.motion->skeleton));
            same = bodies.end() - 1;
        }
        scene.nodes.push_back(add_body(b, d, *same, first_joint));
        s.vertices += same->vertices;
        s.triangles += same->triangles;
        add_motion(b, anim, d, first_joint);
        ++s.skins;
        s.joints += d.motion->joints();
        s.frames = std::max(s.frames, d.motion->frames());
        s.seconds = std::max(s.seconds, d.motion->duration());
    }
    b.model.animations.push_back(std::move(anim));
    b.model.scenes.push_back(std::move(scene));
    b.model.defaultScene = 0;
    std::ostringstream out;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&b.model, out, false, true)) throw Error(what + ": the glTF writer failed");
    std::string bytes = std::move(out).str();
    s.bytes = bytes.size();
    if (summary) *summary = s;
    return bytes;
}

GltfSummary save_glb(const std::string& path, const std::vector<GltfDancer>& dancers) {
    check_output_path(path);
    GltfSummary s;
    const std::string bytes = encode_glb(dancers, path, &s);
    write_file_atomic(path, bytes);
    return s;
}

} // namespace duet::viewer
