// window.h: viewer.show — the interactive window: playback with the music, camera controls,
// the HUD and a Dear ImGui panel (seed, regenerate, IK, footprints, log).
#pragma once

#include "couple.h"

#include <cstdint>
#include <functional>
#include <string>

namespace duet::viewer {

struct ShowOptions {
    int width = 1280, height = 720;
    int samples = 4;
    std::string soundfont;           // "" = default_soundfont()
    bool music = true;
    uint64_t seed = 1;               // shown in the panel, handed to regenerate
    bool ik = true;                  // shown in the panel, handed to regenerate
    // Called by the panel's Regenerate button: fills `out` (leader, partner, plan) and finishes
    // it (Couple::finish, footprints included), or returns false with a message. Empty: the
    // button is disabled.
    std::function<bool(uint64_t seed, bool ik, Couple& out, std::string& error)> regenerate;
    double close_after = -1;         // seconds of wall clock, then close (for tests; < 0: never)
    bool autoplay = false;           // start playing at once
    std::string screenshot_dir = ".";  // where F12 writes screenshot_<n>.png
    std::string screenshot_on_close;   // a PNG of the last frame written when the window closes
    std::function<void(const std::string&)> log;  // one line at a time (the terminal by default)
};

// Runs the window until it is closed. Throws duet::Error when no window can be opened.
void show(Couple couple, const ShowOptions& options);

} // namespace duet::viewer
