// renderer.cpp: shaders, meshes and the draw calls. Everything is instanced so a frame is a
// handful of draw calls, which keeps Mesa's software renderer (llvmpipe) fast.
#include "renderer.h"

#include "font.h"
#include "label_spots.h"
#include "gl.h"

#include "duet/error.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

namespace duet::viewer {

namespace {

// ---- shaders ---------------------------------------------------------------------------

const char* kSolidVS = R"(#version 330 core
layout(location = 0) in vec3 pos;
layout(location = 1) in vec3 normal;
layout(location = 2) in mat4 model;     // 2..5
layout(location = 6) in vec3 colour;
uniform mat4 view_proj;
out vec3 v_normal;
out vec3 v_colour;
out vec3 v_world;
void main() {
    vec4 w = model * vec4(pos, 1.0);
    v_world = w.xyz;
    v_normal = normalize(transpose(inverse(mat3(model))) * normal);
    v_colour = colour;
    gl_Position = view_proj * w;
})";

// The bodies' vertices are posed in world cm already (their model matrix would be the identity):
// the solid shader's lighting without a per-vertex matrix and its inverse. Same values, bit for
// bit, so the same pixels (tests/unit/viewer/test_render.cpp).
const char* kBodyVS = R"(#version 330 core
layout(location = 0) in vec3 pos;
layout(location = 1) in vec3 normal;
layout(location = 6) in vec3 colour;
uniform mat4 view_proj;
out vec3 v_normal;
out vec3 v_colour;
out vec3 v_world;
void main() {
    v_world = pos;
    v_normal = normalize(normal);
    v_colour = colour;
    gl_Position = view_proj * vec4(pos, 1.0);
})";

const char* kSolidFS = R"(#version 330 core
in vec3 v_normal;
in vec3 v_colour;
in vec3 v_world;
uniform vec3 eye;
out vec4 frag;
void main() {
    vec3 n = normalize(v_normal);
    vec3 key = normalize(vec3(0.4, 0.8, 0.45));
    vec3 fill = normalize(vec3(-0.6, 0.3, -0.5));
    float sky = 0.5 + 0.5 * n.y;
    vec3 v = normalize(eye - v_world);
    float spec = pow(max(dot(reflect(-key, n), v), 0.0), 24.0);
    vec3 c = v_colour * (0.30 + 0.15 * sky + 0.60 * max(dot(n, key), 0.0) + 0.20 * max(dot(n, fill), 0.0))
           + vec3(0.18) * spec;
    frag = vec4(c, 1.0);
})";

// The floor: a large square with 50 cm tiles and a grid line every metre, fading into the sky.
const char* kFloorVS = R"(#version 330 core
layout(location = 0) in vec2 xz;
uniform mat4 view_proj;
out vec2 v_xz;
void main() {
    v_xz = xz;
    gl_Position = view_proj * vec4(xz.x, 0.0, xz.y, 1.0);
})";

const char* kFloorFS = R"(#version 330 core
in vec2 v_xz;
uniform vec3 colour_a;
uniform vec3 colour_b;
uniform vec3 sky;
uniform vec2 centre;
out vec4 frag;
void main() {
    vec2 tile = floor(v_xz / 50.0);
    float checker = mod(tile.x + tile.y, 2.0);
    vec3 c = mix(colour_a, colour_b, checker);
    vec2 g = abs(fract(v_xz / 100.0 + 0.5) - 0.5) * 100.0;
    float line = 1.0 - smoothstep(0.6, 1.4, min(g.x, g.y));
    c = mix(c, c * 0.75, line);
    float fade = smoothstep(700.0, 1600.0, length(v_xz - centre));
    frag = vec4(mix(c, sky, fade), 1.0);
})";

// Footprints and shadows: instanced quads on the floor shaped by a signed distance in the
// fragment shader. shape 0 = foot (toe towards +u), 1 = outlined foot, 2 = soft disc.
const char* kPrintVS = R"(#version 330 core
layout(location = 0) in vec2 corner;           // -1..1
layout(location = 1) in vec4 place;           // x, z, yaw, size (half length, cm)
layout(location = 2) in vec4 colour;
layout(location = 3) in float shape;
uniform mat4 view_proj;
uniform float lift;
out vec2 v_uv;
out vec4 v_colour;
flat out int v_shape;
void main() {
    float c = cos(place.z), s = sin(place.z);
    vec2 local = corner * place.w;             // along the foot (u) and across it (v)
    // Forward (cos, -sin) and right (sin, cos) on the floor, as duet/motion.h.
    vec2 xz = place.xy + local.x * vec2(c, -s) + local.y * vec2(s, c);
    v_uv = corner;
    v_colour = colour;
    v_shape = int(shape + 0.5);
    gl_Position = view_proj * vec4(xz.x, lift, xz.y, 1.0);
})";

const char* kPrintFS = R"(#version 330 core
in vec2 v_uv;
in vec4 v_colour;
flat in int v_shape;
out vec4 frag;
void main() {
    if (v_shape == 2) {
        float r = length(v_uv);
        float a = v_colour.a * (1.0 - smoothstep(0.3, 1.0, r));
        if (a <= 0.003) discard;
        frag = vec4(v_colour.rgb, a);
        return;
    }
    // A foot 2 units long: the ball a wide circle forward, the heel a smaller one behind.
    vec2 p = v_uv * vec2(1.0, 2.6);
    float ball = length(p - vec2(0.38, 0.0)) - 0.55;
    float heel = length(p - vec2(-0.55, 0.0)) - 0.40;
    float k = 0.25;
    float h = clamp(0.5 + 0.5 * (heel - ball) / k, 0.0, 1.0);
    float d = mix(heel, ball, h) - k * h * (1.0 - h);
    float aa = 0.04;
    float inside = 1.0 - smoothstep(-aa, aa, d);
    if (v_shape == 1) inside *= smoothstep(-0.16 - aa, -0.16 + aa, d);
    if (inside <= 0.003) discard;
    frag = vec4(v_colour.rgb, v_colour.a * inside);
})";

const char* kUiVS = R"(#version 330 core
layout(location = 0) in vec2 pos;      // pixels from the top-left
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 colour;
uniform vec2 size;
out vec2 v_uv;
out vec4 v_colour;
void main() {
    v_uv = uv;
    v_colour = colour;
    gl_Position = vec4(pos.x / size.x * 2.0 - 1.0, 1.0 - pos.y / size.y * 2.0, 0.0, 1.0);
})";

const char* kUiFS = R"(#version 330 core
in vec2 v_uv;
in vec4 v_colour;
uniform sampler2D atlas;
out vec4 frag;
void main() {
    frag = vec4(v_colour.rgb, v_colour.a * texture(atlas, v_uv).r);
})";

GLuint compile(GLenum type, const char* src, const char* name) {
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = {0};
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        throw Error(std::string("viewer: shader '") + name + "' does not compile: " + log);
    }
    return s;
}

GLuint program(const char* vs, const char* fs, const char* name) {
    GLuint v = compile(GL_VERTEX_SHADER, vs, name), f = compile(GL_FRAGMENT_SHADER, fs, name);
    GLuint p = glCreateProgram();
    glAttachShader(p, v);
    glAttachShader(p, f);
    glLinkProgram(p);
    glDeleteShader(v);
    glDeleteShader(f);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = {0};
        glGetProgramInfoLog(p, sizeof log, nullptr, log);
        throw Error(std::string("viewer: shader '") + name + "' does not link: " + log);
    }
    return p;
}

// ---- meshes ----------------------------------------------------------------------------

struct Mesh {
    GLuint vao = 0, vbo = 0, ibo = 0, instances = 0;
    GLsizei count = 0;
};

// Positions and normals interleaved; a unit sphere (radius 1) or an open cylinder (radius 1,
// y from 0 to 1).
void build_mesh(Mesh& m, bool sphere) {
    const int slices = 14, stacks = sphere ? 9 : 1;
    std::vector<float> v;
    std::vector<unsigned> idx;
    for (int i = 0; i <= stacks; ++i) {
        double phi = sphere ? std::numbers::pi * i / stacks : 0.0;
        for (int j = 0; j <= slices; ++j) {
            double th = 2 * std::numbers::pi * j / slices;
            if (sphere) {
                float x = float(std::sin(phi) * std::cos(th)), y = float(std::cos(phi)), z = float(std::sin(phi) * std::sin(th));
                v.insert(v.end(), {x, y, z, x, y, z});
            } else {
                float x = float(std::cos(th)), z = float(std::sin(th));
                v.insert(v.end(), {x, float(i), z, x, 0.0f, z});
            }
        }
    }
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            unsigned a = unsigned(i * (slices + 1) + j), b = a + unsigned(slices + 1);
            idx.insert(idx.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    glGenVertexArrays(1, &m.vao);
    glBindVertexArray(m.vao);
    glGenBuffers(1, &m.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glGenBuffers(1, &m.ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(idx.size() * sizeof(unsigned)), idx.data(), GL_STATIC_DRAW);
    m.count = GLsizei(idx.size());
    // Per instance: a model matrix (4 columns) and a colour.
    glGenBuffers(1, &m.instances);
    glBindBuffer(GL_ARRAY_BUFFER, m.instances);
    for (int c = 0; c < 4; ++c) {
        glEnableVertexAttribArray(GLuint(2 + c));
        glVertexAttribPointer(GLuint(2 + c), 4, GL_FLOAT, GL_FALSE, 19 * sizeof(float), reinterpret_cast<void*>(size_t(c) * 4 * sizeof(float)));
        glVertexAttribDivisor(GLuint(2 + c), 1);
    }
    glEnableVertexAttribArray(6);
    glVertexAttribPointer(6, 3, GL_FLOAT, GL_FALSE, 19 * sizeof(float), reinterpret_cast<void*>(16 * sizeof(float)));
    glVertexAttribDivisor(6, 1);
    glBindVertexArray(0);
}

void push_instance(std::vector<float>& out, const glm::mat4& model, const glm::vec3& colour) {
    const float* m = glm::value_ptr(model);
    out.insert(out.end(), m, m + 16);
    out.insert(out.end(), {colour.r, colour.g, colour.b});
}

// The rotation taking +Y onto the unit vector d.
glm::mat4 rotate_y_to(const glm::vec3& d) {
    glm::vec3 y(0, 1, 0);
    float c = glm::dot(y, d);
    if (c > 0.9999f) return glm::mat4(1.0f);
    if (c < -0.9999f) return glm::rotate(glm::mat4(1.0f), float(std::numbers::pi), glm::vec3(1, 0, 0));
    glm::vec3 axis = glm::normalize(glm::cross(y, d));
    return glm::rotate(glm::mat4(1.0f), std::acos(c), axis);
}

} // namespace

struct Renderer::Impl {
    GLuint solid = 0, body = 0, floor = 0, print = 0, ui = 0;
    Mesh sphere, cylinder;
    GLuint floor_vao = 0, floor_vbo = 0;
    GLuint print_vao = 0, print_quad = 0, print_instances = 0;
    GLuint ui_vao = 0, ui_vbo = 0, atlas = 0;
    GLuint body_vao = 0, body_positions = 0, body_normals = 0, body_ibo = 0;
    std::shared_ptr<const BodyMesh> indexed;  // the mesh whose triangles body_ibo holds (kept: its address stays unique)
    std::vector<float> sphere_data, cylinder_data, print_data, ui_data;
    const Font& font = Font::builtin();
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {
    Impl& r = *impl_;
    r.solid = program(kSolidVS, kSolidFS, "solid");
    r.body = program(kBodyVS, kSolidFS, "body");
    r.floor = program(kFloorVS, kFloorFS, "floor");
    r.print = program(kPrintVS, kPrintFS, "print");
    r.ui = program(kUiVS, kUiFS, "ui");
    build_mesh(r.sphere, true);
    build_mesh(r.cylinder, false);

    const float floor[] = {-2500, -2500, 2500, -2500, -2500, 2500, 2500, 2500};
    glGenVertexArrays(1, &r.floor_vao);
    glBindVertexArray(r.floor_vao);
    glGenBuffers(1, &r.floor_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, r.floor_vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof floor, floor, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);

    const float quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    glGenVertexArrays(1, &r.print_vao);
    glBindVertexArray(r.print_vao);
    glGenBuffers(1, &r.print_quad);
    glBindBuffer(GL_ARRAY_BUFFER, r.print_quad);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glGenBuffers(1, &r.print_instances);
    glBindBuffer(GL_ARRAY_BUFFER, r.print_instances);
    const GLsizei stride = 9 * sizeof(float);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, nullptr);
    glVertexAttribDivisor(1, 1);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(4 * sizeof(float)));
    glVertexAttribDivisor(2, 1);
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(8 * sizeof(float)));
    glVertexAttribDivisor(3, 1);

    // The bodies: posed positions and normals streamed each frame, each straight from the
    // scene's array; the triangles only when the mesh changes (the partners share one). The
    // solid shader's per-instance model matrix and colour are constant attributes (set per body).
    static_assert(sizeof(glm::vec3) == 3 * sizeof(float));
    glGenVertexArrays(1, &r.body_vao);
    glBindVertexArray(r.body_vao);
    glGenBuffers(1, &r.body_positions);
    glBindBuffer(GL_ARRAY_BUFFER, r.body_positions);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    glGenBuffers(1, &r.body_normals);
    glBindBuffer(GL_ARRAY_BUFFER, r.body_normals);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    glGenBuffers(1, &r.body_ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r.body_ibo);

    glGenVertexArrays(1, &r.ui_vao);
    glBindVertexArray(r.ui_vao);
    glGenBuffers(1, &r.ui_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, r.ui_vbo);
    const GLsizei ui_stride = 8 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, ui_stride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, ui_stride, reinterpret_cast<void*>(2 * sizeof(float)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, ui_stride, reinterpret_cast<void*>(4 * sizeof(float)));
    glBindVertexArray(0);

    glGenTextures(1, &r.atlas);
    glBindTexture(GL_TEXTURE_2D, r.atlas);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, r.font.width, r.font.height, 0, GL_RED, GL_UNSIGNED_BYTE, r.font.alpha.data());
    // Nearest: the pixel font is drawn at whole multiples of its size and stays crisp.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

Renderer::~Renderer() {
    Impl& r = *impl_;
    for (Mesh* m : {&r.sphere, &r.cylinder}) {
        glDeleteVertexArrays(1, &m->vao);
        GLuint b[] = {m->vbo, m->ibo, m->instances};
        glDeleteBuffers(3, b);
    }
    GLuint vaos[] = {r.floor_vao, r.print_vao, r.ui_vao, r.body_vao};
    glDeleteVertexArrays(4, vaos);
    GLuint bufs[] = {r.floor_vbo, r.print_quad, r.print_instances, r.ui_vbo, r.body_positions, r.body_normals, r.body_ibo};
    glDeleteBuffers(7, bufs);
    glDeleteTextures(1, &r.atlas);
    for (GLuint p : {r.solid, r.body, r.floor, r.print, r.ui}) glDeleteProgram(p);
}

void Renderer::text(float x, float y, const std::string& s, const glm::vec3& colour, float scale) {
    Impl& r = *impl_;
    float pen = x;
    for (char ch : s) {
        const Glyph& g = r.font.glyph(ch);
        float x0 = pen + g.x0 * scale, y0 = y + g.y0 * scale, x1 = pen + g.x1 * scale, y1 = y + g.y1 * scale;
        float quad[6][4] = {{x0, y0, g.u0, g.v0}, {x1, y0, g.u1, g.v0}, {x0, y1, g.u0, g.v1},
                            {x1, y0, g.u1, g.v0}, {x1, y1, g.u1, g.v1}, {x0, y1, g.u0, g.v1}};
        if (x1 > x0)
            for (auto& q : quad) r.ui_data.insert(r.ui_data.end(), {q[0], q[1], q[2], q[3], colour.r, colour.g, colour.b, 1.0f});
        pen += g.advance * scale;
    }
}

void Renderer::rect(float x0, float y0, float x1, float y1, const glm::vec4& c) {
    Impl& r = *impl_;
    float u = r.font.white_u, v = r.font.white_v;
    float quad[6][2] = {{x0, y0}, {x1, y0}, {x0, y1}, {x1, y0}, {x1, y1}, {x0, y1}};
    for (auto& q : quad) r.ui_data.insert(r.ui_data.end(), {q[0], q[1], u, v, c.r, c.g, c.b, c.a});
}

void Renderer::flush_2d(int width, int height) {
    Impl& r = *impl_;
    if (r.ui_data.empty()) return;
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glUseProgram(r.ui);
    glUniform2f(glGetUniformLocation(r.ui, "size"), float(width), float(height));
    glUniform1i(glGetUniformLocation(r.ui, "atlas"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, r.atlas);
    glBindVertexArray(r.ui_vao);
    glBindBuffer(GL_ARRAY_BUFFER, r.ui_vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(r.ui_data.size() * sizeof(float)), r.ui_data.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(r.ui_data.size() / 8));
    glBindVertexArray(0);
    r.ui_data.clear();
}

void Renderer::draw(const Scene& scene, const Camera& camera, int width, int height, bool hud) {
    Impl& r = *impl_;
    const Palette& pal = scene.palette;
    glViewport(0, 0, width, height);
    glClearColor(pal.sky.r, pal.sky.g, pal.sky.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glm::mat4 vp = camera.projection(float(width) / float(std::max(1, height))) * camera.view();

    // Floor.
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glUseProgram(r.floor);
    glUniformMatrix4fv(glGetUniformLocation(r.floor, "view_proj"), 1, GL_FALSE, glm::value_ptr(vp));
    glUniform3fv(glGetUniformLocation(r.floor, "colour_a"), 1, glm::value_ptr(pal.floor_a));
    glUniform3fv(glGetUniformLocation(r.floor, "colour_b"), 1, glm::value_ptr(pal.floor_b));
    glUniform3fv(glGetUniformLocation(r.floor, "sky"), 1, glm::value_ptr(pal.sky));
    glUniform2f(glGetUniformLocation(r.floor, "centre"), camera.target.x, camera.target.z);
    glBindVertexArray(r.floor_vao);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);

    // Shadows and footprints: flat, blended, drawn without writing depth so they never fight.
    r.print_data.clear();
    for (const glm::vec3& s : scene.shadows) r.print_data.insert(r.print_data.end(), {s.x, s.y, 0.0f, s.z, 0.0f, 0.0f, 0.0f, 0.35f, 2.0f});
    for (const FloorPrint& p : scene.prints) {
        glm::vec3 c = p.colour;
        float shape = p.state == PrintState::Next || p.state == PrintState::Stance ? 1.0f : 0.0f;
        if (p.state == PrintState::Current) c = glm::mix(c, glm::vec3(1.0f), 0.25f);
        r.print_data.insert(r.print_data.end(), {float(p.print.x), float(p.print.z), float(p.print.yaw), 13.0f, c.r, c.g, c.b, p.alpha, shape});
    }
    if (!r.print_data.empty()) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);
        glUseProgram(r.print);
        glUniformMatrix4fv(glGetUniformLocation(r.print, "view_proj"), 1, GL_FALSE, glm::value_ptr(vp));
        glUniform1f(glGetUniformLocation(r.print, "lift"), 0.3f);
        glBindVertexArray(r.print_vao);
        glBindBuffer(GL_ARRAY_BUFFER, r.print_instances);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(r.print_data.size() * sizeof(float)), r.print_data.data(), GL_STREAM_DRAW);
        glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(r.print_data.size() / 9));
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
    }

    const glm::vec3 eye = camera.eye();
    for (GLuint p : {r.solid, r.body}) {
        glUseProgram(p);
        glUniformMatrix4fv(glGetUniformLocation(p, "view_proj"), 1, GL_FALSE, glm::value_ptr(vp));
        glUniform3fv(glGetUniformLocation(p, "eye"), 1, glm::value_ptr(eye));
    }
    // Bodies: each one skinned mesh (duet/body_mesh.h), posed by the scene.
    glBindVertexArray(r.body_vao);
    for (const Body& b : scene.bodies) {
        glBindBuffer(GL_ARRAY_BUFFER, r.body_positions);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(b.positions.size() * sizeof(glm::vec3)), b.positions.data(), GL_STREAM_DRAW);
        glBindBuffer(GL_ARRAY_BUFFER, r.body_normals);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(b.normals.size() * sizeof(glm::vec3)), b.normals.data(), GL_STREAM_DRAW);
        if (r.indexed != b.mesh) {
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(b.mesh->indices.size() * sizeof(uint32_t)), b.mesh->indices.data(),
                         GL_STATIC_DRAW);
            r.indexed = b.mesh;
        }
        glVertexAttrib3f(6, b.colour.r, b.colour.g, b.colour.b);
        glDrawElements(GL_TRIANGLES, GLsizei(b.mesh->indices.size()), GL_UNSIGNED_INT, nullptr);
    }

    // The joined hands' links: each capsule is a cylinder and two spheres.
    glUseProgram(r.solid);
    r.sphere_data.clear();
    r.cylinder_data.clear();
    for (const Capsule& c : scene.capsules) {
        glm::vec3 d = c.b - c.a;
        float len = glm::length(d);
        push_instance(r.sphere_data, glm::scale(glm::translate(glm::mat4(1.0f), c.a), glm::vec3(c.radius)), c.colour);
        if (len < 1e-3f) continue;
        push_instance(r.sphere_data, glm::scale(glm::translate(glm::mat4(1.0f), c.b), glm::vec3(c.radius)), c.colour);
        glm::mat4 m = glm::translate(glm::mat4(1.0f), c.a) * rotate_y_to(d / len) * glm::scale(glm::mat4(1.0f), glm::vec3(c.radius, len, c.radius));
        push_instance(r.cylinder_data, m, c.colour);
    }
    for (auto [mesh, data] : {std::pair{&r.sphere, &r.sphere_data}, std::pair{&r.cylinder, &r.cylinder_data}}) {
        if (data->empty()) continue;
        glBindVertexArray(mesh->vao);
        glBindBuffer(GL_ARRAY_BUFFER, mesh->instances);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data->size() * sizeof(float)), data->data(), GL_STREAM_DRAW);
        glDrawElementsInstanced(GL_TRIANGLES, mesh->count, GL_UNSIGNED_INT, nullptr, GLsizei(data->size() / 19));
    }
    glBindVertexArray(0);

    // Beat numbers beside their footprints (moved aside where they would cover one another:
    // steps in place put several prints on one spot), then the HUD.
    PlacedBoxes placed;
    for (const Label& l : scene.labels) {
        glm::vec4 clip = vp * glm::vec4(l.at, 1.0f);
        if (clip.w <= 1.0f) continue;
        float sx = (clip.x / clip.w * 0.5f + 0.5f) * float(width);
        float sy = (0.5f - clip.y / clip.w * 0.5f) * float(height);
        if (sx < -50 || sy < -50 || sx > float(width) + 50 || sy > float(height) + 50) continue;
        float w = impl_->font.text_width(l.text);
        const glm::vec2 at = free_spot(placed, {sx, sy}, w * 0.5f + 1, 6.0f);
        text(std::floor(at.x - w * 0.5f), std::floor(at.y - 6.0f), l.text, l.colour * 0.15f, 1.0f);
        text(std::floor(at.x - w * 0.5f) - 1, std::floor(at.y - 6.0f) - 1, l.text, l.colour, 1.0f);
    }
    if (hud) {
        float scale = height >= 600 ? 2.0f : 1.0f;
        auto lines = scene.hud.lines();
        float line_h = r.font.line_height * scale + 4;
        float w = 0;
        for (const auto& s : lines) w = std::max(w, r.font.text_width(s) * scale);
        rect(8, 8, 8 + w + 16, 8 + line_h * float(lines.size()) + 12, glm::vec4(0.0f, 0.0f, 0.0f, 0.55f));
        for (size_t i = 0; i < lines.size(); ++i) {
            glm::vec3 c = i == 1 ? pal.leader * 0.5f + 0.5f : i == 2 ? pal.partner * 0.5f + 0.5f : glm::vec3(1.0f);
            text(16, 14 + line_h * float(i), lines[i], c, scale);
        }
    }
    flush_2d(width, height);
}

// ---- offscreen target ------------------------------------------------------------------

Offscreen::Offscreen(int width, int height, int samples) : w_(width), h_(height), samples_(samples > 1 ? samples : 0) {
    auto make = [&](GLuint& fbo, GLuint& colour, GLuint* depth, int s) {
        glGenFramebuffers(1, &fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glGenRenderbuffers(1, &colour);
        glBindRenderbuffer(GL_RENDERBUFFER, colour);
        if (s) glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_RGBA8, w_, h_);
        else glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w_, h_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
        if (depth) {
            glGenRenderbuffers(1, depth);
            glBindRenderbuffer(GL_RENDERBUFFER, *depth);
            if (s) glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_DEPTH_COMPONENT24, w_, h_);
            else glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w_, h_);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, *depth);
        }
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw Error("viewer: cannot make a " + std::to_string(w_) + "x" + std::to_string(h_) + " framebuffer" +
                        (s ? " with " + std::to_string(s) + " samples" : std::string()));
    };
    make(fbo_, colour_, &depth_, samples_);
    if (samples_) make(resolve_fbo_, resolve_colour_, nullptr, 0);
}

Offscreen::~Offscreen() {
    if (pbo_[0]) glDeleteBuffers(2, pbo_);
    GLuint fbos[] = {fbo_, resolve_fbo_};
    glDeleteFramebuffers(samples_ ? 2 : 1, fbos);
    GLuint rbs[] = {colour_, depth_, resolve_colour_};
    glDeleteRenderbuffers(samples_ ? 3 : 2, rbs);
}

void Offscreen::bind() { glBindFramebuffer(GL_FRAMEBUFFER, fbo_); }

void Offscreen::resolve() {
    GLuint from = fbo_;
    if (samples_) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
        glBlitFramebuffer(0, 0, w_, h_, 0, 0, w_, h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        from = resolve_fbo_;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
}

void Offscreen::read(Image& out) {
    if (out.width != w_ || out.height != h_) out = Image(w_, h_);
    resolve();
    glReadPixels(0, 0, w_, h_, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    out.flip_rows();
}

void Offscreen::start_read(int slot) {
    const GLsizeiptr bytes = GLsizeiptr(w_) * h_ * 4;
    if (!pbo_[0]) {
        glGenBuffers(2, pbo_);
        for (GLuint b : pbo_) {
            glBindBuffer(GL_PIXEL_PACK_BUFFER, b);
            glBufferData(GL_PIXEL_PACK_BUFFER, bytes, nullptr, GL_STREAM_READ);
        }
    }
    resolve();
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pbo_[slot & 1]);
    glReadPixels(0, 0, w_, h_, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFlush();  // start on it now rather than at the next frame's first wait
}

void Offscreen::finish_read(int slot, Image& out) {
    if (out.width != w_ || out.height != h_) out = Image(w_, h_);
    const size_t row = size_t(w_) * 4;
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pbo_[slot & 1]);
    const auto* p = static_cast<const uint8_t*>(glMapBufferRange(GL_PIXEL_PACK_BUFFER, 0, GLsizeiptr(row * size_t(h_)), GL_MAP_READ_BIT));
    if (!p) {
        glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
        throw Error("viewer: cannot map the pixel buffer of a frame");
    }
    // OpenGL's rows are bottom-up: copy them flipped, in one pass.
    for (int y = 0; y < h_; ++y) std::memcpy(out.at(0, h_ - 1 - y), p + size_t(y) * row, row);
    glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

} // namespace duet::viewer
