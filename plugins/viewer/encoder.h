// encoder.h: a video file made by the external ffmpeg program, fed raw yuv420p frames (yuv.h)
// on its standard input, with an optional audio file muxed in.
#pragma once

#include "image.h"

#include <string>
#include <sys/types.h>
#include <vector>

namespace duet::viewer {

struct EncoderOptions {
    std::string path;          // where ffmpeg writes (the caller's temporary name)
    std::string format;        // ffmpeg's muxer: "mp4", "matroska", ... (from the final name)
    int width = 1280, height = 720;
    double fps = 30;
    std::string audio;         // an audio file to mux ("" for none)
    double audio_from = 0;     // seconds into the audio where the video starts
    double audio_length = -1;  // seconds of audio to keep (< 0: to its end)
    std::string ffmpeg = "ffmpeg";
};

// The ffmpeg muxer name for a file name's extension (.mp4 -> mp4, .mkv -> matroska, .mov, .webm,
// .avi); throws duet::Error listing the known extensions otherwise.
std::string muxer_for(const std::string& path);

// The argument list given to ffmpeg (for tests and the log).
std::vector<std::string> ffmpeg_arguments(const EncoderOptions& o);

// Runs `program` with `args` and waits; returns its exit status (127 when it cannot start).
int run_program(const std::string& program, const std::vector<std::string>& args);  // stdout discarded

// Runs `program args` and returns what it printed on standard output; "" when it failed.
std::string program_output(const std::string& program, const std::vector<std::string>& args);

class Encoder {
public:
    explicit Encoder(const EncoderOptions& o);  // starts ffmpeg; throws duet::Error if it cannot
    ~Encoder();                                  // kills ffmpeg if finish() was not called
    Encoder(const Encoder&) = delete;
    Encoder& operator=(const Encoder&) = delete;
    void write(const Image& frame);              // throws when ffmpeg has gone away
    void finish();                               // closes the pipe, waits; throws on failure

private:
    EncoderOptions o_;
    pid_t pid_ = -1;
    int fd_ = -1;
    std::vector<uint8_t> yuv_;  // the frame being written, as yuv420p
};

} // namespace duet::viewer
