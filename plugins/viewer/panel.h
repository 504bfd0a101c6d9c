// panel.h: the window's Dear ImGui panel (Debian's libimgui-dev, GLFW + OpenGL 3 backends).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

struct GLFWwindow;

namespace duet::viewer {

// What the panel shows and edits; the window reads the flags back after each frame.
struct PanelState {
    int seed = 1;
    bool ik = true;
    bool footprints = true;
    bool can_regenerate = false;
    bool regenerate_clicked = false;  // set by the panel, cleared by the window
    bool playing = false;
    double time = 0, duration = 0, speed = 1;
    std::string audio;                // the music's status line
    std::vector<std::string> log;     // newest last
};

class Panel {
public:
    explicit Panel(GLFWwindow* window);  // installs ImGui's callbacks, chained to the window's own
    ~Panel();
    Panel(const Panel&) = delete;
    Panel& operator=(const Panel&) = delete;
    void draw(PanelState& state);        // one ImGui frame, rendered into the bound framebuffer
    bool wants_keyboard() const;
    bool wants_mouse() const;
};

} // namespace duet::viewer
