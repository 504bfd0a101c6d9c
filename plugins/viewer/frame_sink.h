// frame_sink.h: where rendered frames go — the video encoder and/or numbered PNG files — on a
// thread of its own, so the next frame is drawn while this one is encoded (render.cpp).
//
// Frames are written in the order they were pushed. A few frame buffers circulate between the
// drawing thread and the writer (free() hands one out, push() gives it back filled), so memory
// stays at a few frames however long the video.
#pragma once

#include "encoder.h"
#include "image.h"

#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

namespace duet::viewer {

class FrameSink {
public:
    // `encoder` may be null (no video), `frames` "" (no PNG files). `depth`: frames that may wait.
    FrameSink(Encoder* encoder, std::string frames, int depth = 3);
    ~FrameSink();  // stops the writer after the frame it is on (finish() was not reached)
    FrameSink(const FrameSink&) = delete;
    FrameSink& operator=(const FrameSink&) = delete;

    // A buffer to fill (blocks while every buffer is waiting to be written).
    Image free();
    // Queues frame number `index` (1-based, for the PNG name). Throws the writer's error, if any.
    void push(Image frame, int index);
    // Waits until every frame is written; throws the writer's error, if any.
    void finish();
    int written() const { return written_; }

private:
    void run();
    void rethrow();

    Encoder* encoder_;
    std::string frames_;
    std::mutex m_;
    std::condition_variable changed_;
    std::deque<std::pair<Image, int>> queue_;
    std::deque<Image> spare_;
    int buffers_ = 0, depth_;
    bool closing_ = false;
    std::exception_ptr error_;
    std::atomic<int> written_{0};
    std::thread worker_;
};

} // namespace duet::viewer
