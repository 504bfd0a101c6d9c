// render.cpp: runs fluidsynth as a child process (it is a tool, not a library dependency).
#include "render.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace duet::test {

std::string fluidsynth_missing() {
    if (std::system("command -v fluidsynth > /dev/null 2>&1") != 0)
        return "fluidsynth is not installed (apt-get install fluidsynth fluid-soundfont-gm)";
    if (!std::filesystem::exists(soundfont_path))
        return std::string(soundfont_path) + " is missing (apt-get install fluid-soundfont-gm)";
    return "";
}

void render_midi_file(const std::string& midi_path, const std::string& out_wav) {
    std::string command = "fluidsynth -ni -g 0.8 -r 44100 -F '" + out_wav + "' " + soundfont_path +
                          " '" + midi_path + "' > /dev/null 2>&1";
    if (std::system(command.c_str()) != 0 || !std::filesystem::exists(out_wav))
        throw std::runtime_error("fluidsynth failed: " + command);
}

std::string render_midi(const std::string& midi_bytes, const std::string& dir, const std::string& name) {
    std::string mid = dir + "/" + name + ".mid", wav = dir + "/" + name + ".wav";
    {
        std::ofstream out(mid, std::ios::binary);
        out.write(midi_bytes.data(), std::streamsize(midi_bytes.size()));
        if (!out) throw std::runtime_error("cannot write " + mid);
    }
    render_midi_file(mid, wav);
    return wav;
}

} // namespace duet::test
