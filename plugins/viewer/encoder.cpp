// encoder.cpp: ffmpeg through posix_spawn and a pipe (no shell, so no quoting of paths).
#include "encoder.h"

#include "duet/error.h"
#include "yuv.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace duet::viewer {

std::string muxer_for(const std::string& path) {
    auto dot = path.rfind('.');
    std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext == "mp4" || ext == "m4v") return "mp4";
    if (ext == "mkv") return "matroska";
    if (ext == "mov") return "mov";
    if (ext == "webm") return "webm";
    if (ext == "avi") return "avi";
    throw Error(path + ": unknown video file type '." + ext + "' (expected one of: .mp4, .mkv, .mov, .webm, .avi)");
}

std::vector<std::string> ffmpeg_arguments(const EncoderOptions& o) {
    char size[32], rate[32];
    std::snprintf(size, sizeof size, "%dx%d", o.width, o.height);
    std::snprintf(rate, sizeof rate, "%.6g", o.fps);
    std::vector<std::string> a = {"-hide_banner", "-loglevel", "error", "-nostdin", "-y",
                                  "-f", "rawvideo", "-pix_fmt", "yuv420p", "-s", size, "-framerate", rate, "-i", "pipe:0"};
    if (!o.audio.empty()) {
        if (o.audio_from > 0) a.insert(a.end(), {"-ss", std::to_string(o.audio_from)});
        if (o.audio_length >= 0) a.insert(a.end(), {"-t", std::to_string(o.audio_length)});
        a.insert(a.end(), {"-i", o.audio});
    }
    a.insert(a.end(), {"-map", "0:v"});
    if (!o.audio.empty()) a.insert(a.end(), {"-map", "1:a"});
    bool webm = o.format == "webm";
    if (webm) a.insert(a.end(), {"-c:v", "libvpx-vp9", "-deadline", "realtime", "-cpu-used", "8"});
    // subme=1 (veryfast's is 2): a quarter less of x264's time; on 300 frames of the main job's
    // video 13 % more bytes at 0.4 dB more PSNR than veryfast alone (superfast: +170 % bytes).
    else a.insert(a.end(), {"-c:v", "libx264", "-preset", "veryfast", "-crf", "20", "-tune", "animation", "-x264-params", "subme=1"});
    a.insert(a.end(), {"-pix_fmt", "yuv420p"});
    if (!o.audio.empty()) {
        if (webm) a.insert(a.end(), {"-c:a", "libopus", "-b:a", "128k"});
        else a.insert(a.end(), {"-c:a", "aac", "-b:a", "160k"});
    }
    // Same frames and song, same bytes: no encoder version strings, no creation time.
    a.insert(a.end(), {"-fflags", "+bitexact", "-flags:v", "+bitexact", "-flags:a", "+bitexact",
                       "-map_metadata", "-1", "-f", o.format, o.path});
    return a;
}

namespace {

std::vector<char*> argv_of(const std::string& program, const std::vector<std::string>& args) {
    std::vector<char*> v;
    v.push_back(const_cast<char*>(program.c_str()));
    for (const auto& s : args) v.push_back(const_cast<char*>(s.c_str()));
    v.push_back(nullptr);
    return v;
}

int wait_for(pid_t pid) {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return -1;
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

} // namespace

int run_program(const std::string& program, const std::vector<std::string>& args) {
    auto argv = argv_of(program, args);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    pid_t pid = -1;
    int rc = posix_spawnp(&pid, program.c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) return 127;
    return wait_for(pid);
}

std::string program_output(const std::string& program, const std::vector<std::string>& args) {
    int fds[2];
    if (pipe(fds) != 0) return "";
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&fa, fds[0]);
    auto argv = argv_of(program, args);
    pid_t pid = -1;
    int rc = posix_spawnp(&pid, program.c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    close(fds[1]);
    std::string out;
    if (rc == 0) {
        char buf[4096];
        ssize_t n;
        while ((n = read(fds[0], buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR))
            if (n > 0) out.append(buf, size_t(n));
    }
    close(fds[0]);
    if (rc != 0) return "";
    return wait_for(pid) == 0 ? out : "";
}

Encoder::Encoder(const EncoderOptions& o) : o_(o) {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) throw Error("viewer: cannot make a pipe to ffmpeg: " + std::string(std::strerror(errno)));
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fds[0], STDIN_FILENO);
    auto args = ffmpeg_arguments(o);
    auto argv = argv_of(o.ffmpeg, args);
    int rc = posix_spawnp(&pid_, o.ffmpeg.c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    close(fds[0]);
    if (rc != 0) {
        close(fds[1]);
        pid_ = -1;
        throw Error("viewer: cannot run " + o.ffmpeg + ": " + std::strerror(rc) + " (install Debian's ffmpeg)");
    }
    fd_ = fds[1];
    // A pipe of 1 MB (Linux's usual pipe-max-size) rather than 64 kB: a 1280 x 720 frame goes
    // through in two writes, not twenty-two. Best effort: where it is refused the default works.
    fcntl(fd_, F_SETPIPE_SZ, 1 << 20);
    // A dead ffmpeg must surface as an error from write(), not kill the host with SIGPIPE.
    std::signal(SIGPIPE, SIG_IGN);
}

Encoder::~Encoder() {
    if (fd_ >= 0) close(fd_);
    if (pid_ > 0) {
        kill(pid_, SIGTERM);
        wait_for(pid_);
    }
}

void Encoder::write(const Image& frame) {
    if (frame.width != o_.width || frame.height != o_.height) throw Error("viewer: frame size differs from the video's");
    // Converted here, on the frame sink's thread, while the next frame is drawn: ffmpeg's own
    // conversion from RGBA cost more, and the pipe carries 1.5 bytes a pixel instead of 4.
    to_yuv420p(frame, yuv_);
    const uint8_t* p = yuv_.data();
    size_t left = yuv_.size();
    while (left > 0) {
        ssize_t n = ::write(fd_, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw Error(o_.path + ": ffmpeg stopped taking frames (see its message above)");
        p += n;
        left -= size_t(n);
    }
}

void Encoder::finish() {
    close(fd_);
    fd_ = -1;
    int status = wait_for(pid_);
    pid_ = -1;
    if (status != 0) throw Error(o_.path + ": ffmpeg failed with status " + std::to_string(status));
}

} // namespace duet::viewer
