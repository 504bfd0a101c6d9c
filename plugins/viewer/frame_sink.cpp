// frame_sink.cpp: one writer thread and a bounded queue of frames.
#include "frame_sink.h"

#include "duet/files.h"

#include <cstdio>
#include <filesystem>

namespace duet::viewer {

FrameSink::FrameSink(Encoder* encoder, std::string frames, int depth)
    : encoder_(encoder), frames_(std::move(frames)), depth_(std::max(1, depth)) {
    worker_ = std::thread([this] { run(); });
}

FrameSink::~FrameSink() {
    {
        std::lock_guard<std::mutex> lock(m_);
        closing_ = true;
        queue_.clear();
    }
    changed_.notify_all();
    if (worker_.joinable()) worker_.join();
}

void FrameSink::rethrow() {
    if (error_) std::rethrow_exception(error_);
}

Image FrameSink::free() {
    std::unique_lock<std::mutex> lock(m_);
    // The writer holds at most one buffer outside the queue, so depth + 1 buffers keep it busy.
    changed_.wait(lock, [&] { return error_ || !spare_.empty() || buffers_ <= depth_; });
    rethrow();
    if (spare_.empty()) {
        ++buffers_;
        return Image();
    }
    Image img = std::move(spare_.front());
    spare_.pop_front();
    return img;
}

void FrameSink::push(Image frame, int index) {
    {
        std::lock_guard<std::mutex> lock(m_);
        rethrow();
        queue_.emplace_back(std::move(frame), index);
    }
    changed_.notify_all();
}

void FrameSink::finish() {
    {
        std::unique_lock<std::mutex> lock(m_);
        closing_ = true;
    }
    changed_.notify_all();
    if (worker_.joinable()) worker_.join();
    rethrow();
}

void FrameSink::run() {
    for (;;) {
        std::pair<Image, int> job;
        {
            std::unique_lock<std::mutex> lock(m_);
            changed_.wait(lock, [&] { return closing_ || !queue_.empty(); });
            if (queue_.empty()) return;
            job = std::move(queue_.front());
            queue_.pop_front();
        }
        try {
            if (encoder_) encoder_->write(job.first);
            if (!frames_.empty()) {
                char name[32];
                std::snprintf(name, sizeof name, "frame_%06d.png", job.second);
                write_file_atomic((std::filesystem::path(frames_) / name).string(), encode_png(job.first, 1));
            }
        } catch (...) {
            std::lock_guard<std::mutex> lock(m_);
            error_ = std::current_exception();
            queue_.clear();
            changed_.notify_all();
            return;
        }
        ++written_;
        {
            std::lock_guard<std::mutex> lock(m_);
            spare_.push_back(std::move(job.first));
        }
        changed_.notify_all();
    }
}

} // namespace duet::viewer
