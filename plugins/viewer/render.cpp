// render.cpp: the headless loop — context, offscreen target, frames to PNG and/or ffmpeg.
#include "render.h"

#include "audio.h"
#include "context.h"
#include "encoder.h"
#include "frame_sink.h"
#include "renderer.h"

#include "duet/error.h"
#include "duet/files.h"
#include "duet/interrupt.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <malloc.h>
#include <unistd.h>

namespace duet::viewer {

namespace fs = std::filesystem;

int frame_count(double seconds, double fps) {
    if (!(seconds > 0) || !(fps > 0)) return 1;
    return std::max(1, int(std::llround(seconds * fps)));
}

namespace {

void check_options(const RenderOptions& o) {
    if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192)
        throw Error("viewer: size " + std::to_string(o.width) + "x" + std::to_string(o.height) + " out of range (expected 16..8192 each)");
    if (o.video.size() && (o.width % 2 || o.height % 2))
        throw Error("viewer: video size must be even for yuv420p (got " + std::to_string(o.width) + "x" + std::to_string(o.height) + ")");
    if (!(o.fps > 0 && o.fps <= 240)) throw Error("viewer: fps " + std::to_string(o.fps) + " out of range (expected 0 < fps <= 240)");
    if (o.from < 0) throw Error("viewer: 'from' must not be negative");
}

Camera camera_for(const RenderOptions& o, const Scene& s) {
    Camera c = Camera::of(o.camera);
    if (o.camera == CameraPreset::Follow) c.target = s.focus;
    return c;
}

void make_parent(const std::string& path) {
    fs::path p = fs::path(path).parent_path();
    if (!p.empty()) fs::create_directories(p);
}

// A temporary name beside `path` that ffmpeg and FluidSynth write before the rename.
std::string temp_beside(const std::string& path, const std::string& tag) {
    fs::path p(path);
    return (p.parent_path() / ("." + p.filename().string() + "." + tag + "-" + std::to_string(::getpid()))).string();
}

struct TempFile {
    std::string path;
    ~TempFile() {
        std::error_code ec;
        if (!path.empty()) fs::remove(path, ec);
    }
};

// The audio to mux: the song's own file for audio songs, its MIDI rendered to WAV otherwise.
std::string prepare_audio(const Couple& c, const RenderOptions& o, TempFile& wav, std::string& note) {
    if (!o.audio) return note = "audio off", "";
    if (!c.song || c.song->path.empty()) return note = "no song file: the video is silent", "";
    if (!fs::exists(c.song->path)) return note = c.song->path + ": not found: the video is silent", "";
    if (c.song->source == "audio") return note = "muxed " + c.song->path, c.song->path;
    std::string sf = o.soundfont.empty() ? default_soundfont() : o.soundfont;
    if (sf.empty()) return note = "no soundfont (fluid-soundfont-gm): the video is silent", "";
    wav.path = temp_beside(o.video, "wav");
    render_midi_to_wav(c.song->path, sf, wav.path);
    note = "muxed " + c.song->path + " rendered with " + sf;
    return wav.path;
}

// Mesa's software renderer allocates and frees megabytes of vertex and scene memory for every
// frame, which glibc hands out as fresh mappings (or trims off the heap when freed): page faults
// every frame. perf, 120 frames of two mannequins with ffmpeg: 224k faults and 6.6 s of CPU
// before, 33k and 3.5 s with these settings; for the main job's dancers, whose frames cost
// mostly rasterizing and x264, the saving is a few percent. Holding the memory in the heap costs
// at most the trim threshold between frames.
void keep_frame_memory() {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

struct Headless {
    std::unique_ptr<GlContext> context;
    std::unique_ptr<Renderer> renderer;
    std::unique_ptr<Offscreen> target;
    Headless(const RenderOptions& o) {
        keep_frame_memory();
        context = make_headless_context(o.context);
        renderer = std::make_unique<Renderer>();
        target = std::make_unique<Offscreen>(o.width, o.height, o.samples);
    }
    void draw(const Couple& c, double t, const RenderOptions& o) {
        Scene s = build_scene(c, t, o.scene);
        target->bind();
        renderer->draw(s, camera_for(o, s), o.width, o.height, o.hud);
    }
    void draw(const Couple& c, double t, const RenderOptions& o, Image& out) {
        draw(c, t, o);
        target->read(out);
    }
};

} // namespace

Image snapshot(const Couple& c, double t, const RenderOptions& o) {
    check_options(o);
    Headless h(o);
    Image img;
    h.draw(c, t, o, img);
    return img;
}

RenderResult render(const Couple& c, const RenderOptions& o) {
    check_options(o);
    if (o.frames.empty() && o.video.empty()) throw Error("viewer.render: nothing to write (give 'frames', 'video' or both)");
    auto start = std::chrono::steady_clock::now();
    double to = o.to >= 0 ? o.to : c.duration();
    if (!(to > o.from)) throw Error("viewer.render: empty time span from " + std::to_string(o.from) + " to " + std::to_string(to) + " s");
    int n = frame_count(to - o.from, o.fps);

    RenderResult result;
    Headless h(o);
    result.context = h.context->describe();
    if (!o.frames.empty()) fs::create_directories(o.frames);

    TempFile wav, video_tmp;
    std::unique_ptr<Encoder> encoder;
    if (!o.video.empty()) {
        check_output_path(o.video);
        make_parent(o.video);
        EncoderOptions e;
        e.format = muxer_for(o.video);
        e.path = video_tmp.path = temp_beside(o.video, "partial");
        e.width = o.width;
        e.height = o.height;
        e.fps = o.fps;
        e.audio = prepare_audio(c, o, wav, result.audio);
        e.audio_from = o.from;
        e.audio_length = n / o.fps;
        encoder = std::make_unique<Encoder>(e);
    }

    // Three things overlap: drawing frame i, the read-back of frame i - 1 (a pixel buffer, while
    // frame i is drawn) and the writing of frame i - 2 and older (the sink's thread, ffmpeg).
    FrameSink sink(encoder.get(), o.frames);
    auto last_report = start;
    auto report = [&](int done) {
        auto now = std::chrono::steady_clock::now();
        if (!o.progress || (now - last_report <= std::chrono::seconds(2) && done != n)) return;
        last_report = now;
        double el = std::chrono::duration<double>(now - start).count();
        double rate = done / std::max(1e-9, el);
        char line[160];
        std::snprintf(line, sizeof line, "viewer: frame %d/%d (%.0f%%), %.1f frames/s, %.0f s, about %.0f s left",
                      done, n, 100.0 * done / n, rate, el, (n - done) / std::max(1e-9, rate));
        o.progress(line);
    };
    auto hand_over = [&](int i) {  // frame i (0-based) from its pixel buffer to the sink
        Image frame = sink.free();
        h.target->finish_read(i, frame);
        sink.push(std::move(frame), i + 1);
    };
    for (int i = 0; i < n; ++i) {
        throw_if_interrupted();  // Ctrl-C in the REPL; the sink, the encoder and temporary files clean up
        h.draw(c, o.from + i / o.fps, o);
        h.target->start_read(i);
        if (i > 0) hand_over(i - 1);
        if (i + 1 < n) report(i + 1);
    }
    hand_over(n - 1);
    sink.finish();
    report(n);
    if (encoder) {
        encoder->finish();
        fs::rename(video_tmp.path, o.video);
        video_tmp.path.clear();
    }
    result.frames = n;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.render_fps = n / std::max(1e-9, result.seconds);
    return result;
}

} // namespace duet::viewer
