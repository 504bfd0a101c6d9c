// window.cpp: the interactive loop of viewer.show.
#include "window.h"

#include "audio.h"
#include "audio_file.h"
#include "camera.h"
#include "context.h"
#include "gl.h"
#include "panel.h"
#include "renderer.h"
#include "scene.h"

#include "duet/error.h"
#include "duet/files.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

namespace duet::viewer {

namespace {

struct State {
    Couple couple;
    Camera camera = Camera::of(CameraPreset::Follow);
    PanelState panel;
    Panel* imgui = nullptr;
    double t = 0, speed = 1;
    bool playing = false, seek = false, screenshot = false;
    bool dragging = false;
    double mouse_x = 0, mouse_y = 0;
    std::function<void(const std::string&)> log;

    void say(const std::string& line) {
        panel.log.push_back(line);
        if (panel.log.size() > 200) panel.log.erase(panel.log.begin());
        if (log) log(line);
    }
    // The neighbouring beat before or after t, on the couple's clock.
    double step_beat(int dir) const {
        const double b = couple.clock.beat_at(t);
        const double next = dir > 0 ? std::floor(b + 1e-6) + 1 : std::ceil(b - 1e-6) - 1;
        return std::max(0.0, couple.clock.time(std::max(0.0, next)));
    }
};

State* state_of(GLFWwindow* w) { return static_cast<State*>(glfwGetWindowUserPointer(w)); }

void on_key(GLFWwindow* w, int key, int, int action, int) {
    State& s = *state_of(w);
    if (action == GLFW_RELEASE || (s.imgui && s.imgui->wants_keyboard())) return;
    switch (key) {
    case GLFW_KEY_SPACE: s.playing = !s.playing, s.seek = true; break;
    case GLFW_KEY_LEFT: s.t = s.step_beat(-1), s.seek = true; break;
    case GLFW_KEY_RIGHT: s.t = s.step_beat(+1), s.seek = true; break;
    case GLFW_KEY_LEFT_BRACKET: s.speed = std::max(0.25, s.speed / 1.25), s.seek = true; break;
    case GLFW_KEY_RIGHT_BRACKET: s.speed = std::min(4.0, s.speed * 1.25), s.seek = true; break;
    case GLFW_KEY_HOME: s.t = 0, s.seek = true; break;
    case GLFW_KEY_1: s.camera = Camera::of(CameraPreset::Front); break;
    case GLFW_KEY_2: s.camera = Camera::of(CameraPreset::Top); break;
    case GLFW_KEY_3: s.camera = Camera::of(CameraPreset::Follow); break;
    case GLFW_KEY_F12: s.screenshot = true; break;
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(w, GLFW_TRUE); break;
    default: break;
    }
}

void on_button(GLFWwindow* w, int button, int action, int) {
    State& s = *state_of(w);
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    s.dragging = action == GLFW_PRESS && !(s.imgui && s.imgui->wants_mouse());
    glfwGetCursorPos(w, &s.mouse_x, &s.mouse_y);
}

void on_cursor(GLFWwindow* w, double x, double y) {
    State& s = *state_of(w);
    if (s.dragging) s.camera.orbit(float(-(x - s.mouse_x) * 0.006), float((y - s.mouse_y) * 0.006));
    s.mouse_x = x;
    s.mouse_y = y;
}

void on_scroll(GLFWwindow* w, double, double dy) {
    State& s = *state_of(w);
    if (s.imgui && s.imgui->wants_mouse()) return;
    s.camera.zoom(float(std::pow(0.9, dy)));
}

void write_screenshot(const std::string& path, int w, int h) {
    Image img(w, h);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    img.flip_rows();
    for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
    write_file_atomic(path, encode_png(img, 6));
}

} // namespace

void show(Couple couple, const ShowOptions& o) {
    auto context = make_window_context(o.width, o.height, "duet viewer", o.samples);
    GLFWwindow* win = context->window();
    State s;
    s.couple = std::move(couple);
    s.log = o.log;
    s.playing = o.autoplay;
    s.seek = true;
    s.panel.seed = int(o.seed);
    s.panel.ik = o.ik;
    s.panel.can_regenerate = bool(o.regenerate);
    glfwSetWindowUserPointer(win, &s);
    glfwSetKeyCallback(win, on_key);
    glfwSetMouseButtonCallback(win, on_button);
    glfwSetCursorPosCallback(win, on_cursor);
    glfwSetScrollCallback(win, on_scroll);
    glfwSwapInterval(1);
    Renderer renderer;
    Panel panel(win);  // after our callbacks, so ImGui chains to them
    s.imgui = &panel;
    s.say(context->describe());

    // The song's sound: a MIDI file through the soundfont, or the audio file it was tracked from.
    std::unique_ptr<MidiPlayer> music;
    std::unique_ptr<AudioFilePlayer> recording;
    const bool have_file = s.couple.song && std::filesystem::exists(s.couple.song->path);
    if (o.music && have_file && s.couple.song->source == "midi") {
        music = std::make_unique<MidiPlayer>(s.couple.song->path, o.soundfont.empty() ? default_soundfont() : o.soundfont,
                                             s.couple.song->ppq);
        s.panel.audio = music->status();
    } else if (o.music && have_file && s.couple.song->source == "audio") {
        recording = std::make_unique<AudioFilePlayer>(s.couple.song->path);
        s.panel.audio = recording->status();
    } else {
        s.panel.audio = s.couple.song ? "no MIDI or audio file for the song: silent" : "no song: silent";
    }
    s.say(s.panel.audio);  // said once; the viewer then runs silent if it is

    auto start = std::chrono::steady_clock::now(), last = start;
    int shots = 0;
    int fbw = 0, fbh = 0;
    while (!glfwWindowShouldClose(win)) {
        glfwPollEvents();
        auto now = std::chrono::steady_clock::now();
        double dt = std::chrono::duration<double>(now - last).count();
        last = now;
        double duration = s.couple.duration();
        if (s.playing) {
            s.t += dt * s.speed;
            if (s.t >= duration) s.t = duration, s.playing = false, s.seek = true;
        }
        if (music && music->audible()) {
            if (s.seek) {
                if (s.playing && s.couple.song) music->play_from(s.couple.song->quarter_at_time(s.t), s.speed);
                else music->pause();
            } else if (s.playing && s.couple.song) {
                // The audio is the clock while it plays: follow it when the two drift apart.
                double audio_t = s.couple.song->time_at_quarter(music->quarter());
                if (std::abs(audio_t - s.t) > 0.15) s.t = audio_t;
            }
        } else if (recording && recording->audible()) {
            if (s.seek) {
                if (s.playing) recording->play_from(s.t, s.speed);
                else recording->pause();
                // The recording is not resampled: say so in the panel while the speed is not 1.
                s.panel.audio = std::abs(s.speed - 1) < 1e-9 ? recording->status() : recording->status() + " (silent at this speed)";
            } else if (s.playing && std::abs(recording->seconds() - s.t) > 0.15) {
                s.t = recording->seconds();  // the audio is the clock here too
            }
        }
        s.seek = false;

        SceneOptions so;
        so.footprints = s.panel.footprints;
        Scene scene = build_scene(s.couple, s.t, so);
        if (s.camera.preset != CameraPreset::Front) s.camera.target = glm::vec3(scene.focus.x, s.camera.target.y, scene.focus.z);
        glfwGetFramebufferSize(win, &fbw, &fbh);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        renderer.draw(scene, s.camera, fbw, fbh, true);
        if (s.screenshot) {
            s.screenshot = false;
            std::string path = (std::filesystem::path(o.screenshot_dir) / ("screenshot_" + std::to_string(++shots) + ".png")).string();
            try {
                write_screenshot(path, fbw, fbh);
                s.say("screenshot: " + path);
            } catch (const Error& e) {
                s.say(e.what());
            }
        }
        s.panel.playing = s.playing;
        s.panel.time = s.t;
        s.panel.duration = duration;
        s.panel.speed = s.speed;
        panel.draw(s.panel);
        if (s.panel.regenerate_clicked) {
            s.panel.regenerate_clicked = false;
            Couple fresh = s.couple;
            std::string error;
            if (o.regenerate(uint64_t(s.panel.seed), s.panel.ik, fresh, error)) {
                s.couple = std::move(fresh);
                s.t = 0;
                s.seek = true;
                s.say("regenerated with seed " + std::to_string(s.panel.seed) + (s.panel.ik ? ", IK on" : ", IK off"));
            } else {
                s.say("regenerate failed: " + error);
            }
        }
        bool closing = o.close_after >= 0 && std::chrono::duration<double>(now - start).count() >= o.close_after;
        if (closing && !o.screenshot_on_close.empty()) write_screenshot(o.screenshot_on_close, fbw, fbh);
        glfwSwapBuffers(win);
        if (closing) glfwSetWindowShouldClose(win, GLFW_TRUE);
    }
    if (music) music->pause();
    if (recording) recording->pause();
}

} // namespace duet::viewer
