// panel.cpp: the ImGui panel.
#include "panel.h"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

namespace duet::viewer {

Panel::Panel(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the user's folder
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
}

Panel::~Panel() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

bool Panel::wants_keyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }
bool Panel::wants_mouse() const { return ImGui::GetIO().WantCaptureMouse; }

void Panel::draw(PanelState& s) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 330, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(320, 330), ImGuiCond_FirstUseEver);
    ImGui::Begin("duet");
    ImGui::Text("%s  %.2f / %.2f s  x%.2f", s.playing ? "playing" : "paused", s.time, s.duration, s.speed);
    ImGui::InputInt("seed", &s.seed);
    if (!s.can_regenerate) ImGui::BeginDisabled();
    if (ImGui::Button("Regenerate")) s.regenerate_clicked = true;
    if (!s.can_regenerate) {
        ImGui::EndDisabled();
        ImGui::SameLine();
        ImGui::TextDisabled("(no regenerate callback)");
    }
    ImGui::Checkbox("IK (hands joined)", &s.ik);
    ImGui::Checkbox("footprints", &s.footprints);
    ImGui::TextWrapped("%s", s.audio.c_str());
    ImGui::Separator();
    ImGui::TextDisabled("space play/pause, arrows one beat, [ ] speed,");
    ImGui::TextDisabled("Home restart, 1 2 3 cameras, F12 screenshot");
    ImGui::Separator();
    ImGui::BeginChild("log", ImVec2(0, 0), true);
    for (const auto& line : s.log) ImGui::TextWrapped("%s", line.c_str());
    if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY()) ImGui::SetScrollHereY(1.0f);
    ImGui::EndChild();
    ImGui::End();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

} // namespace duet::viewer
