// render.h: headless rendering — one snapshot, PNG frames, and a video with the song's audio.
#pragma once

#include "camera.h"
#include "couple.h"
#include "image.h"
#include "scene.h"

#include <functional>
#include <string>

namespace duet::viewer {

struct RenderOptions {
    int width = 1280, height = 720;
    double fps = 30;
    double from = 0;            // seconds
    double to = -1;             // seconds; < 0: the end of the couple's duration
    std::string frames;         // folder for frame_000001.png ... ("" for none)
    std::string video;          // video file (.mp4, .mkv, .mov, .webm, .avi) ("" for none)
    bool audio = true;          // mux the song's audio into the video when there is one
    std::string soundfont;      // "" = default_soundfont()
    int samples = 0;            // multisampling (0 or 1: none); 4 smooths edges at about 3x the cost
    CameraPreset camera = CameraPreset::Follow;
    SceneOptions scene;
    bool hud = true;
    std::string context = "auto";  // see make_headless_context
    // Called now and then with a progress line, and once at the end; none: silent.
    std::function<void(const std::string&)> progress;
};

struct RenderResult {
    int frames = 0;             // frames rendered
    double seconds = 0;         // wall-clock time of the whole job
    double render_fps = 0;      // frames per second achieved
    std::string audio;          // "muxed <file>", or why the video has no sound
    std::string context;        // which OpenGL context rendered
};

// The number of frames a span of `seconds` at `fps` has: round(seconds * fps), at least 1.
int frame_count(double seconds, double fps);

RenderResult render(const Couple& couple, const RenderOptions& options);

// One frame at time t (the same drawing as render's frames).
Image snapshot(const Couple& couple, double t, const RenderOptions& options);

} // namespace duet::viewer
