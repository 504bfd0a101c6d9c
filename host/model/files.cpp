// Reading inputs and writing outputs atomically (duet/files.h).
#include "duet/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>

#include "duet/error.h"

namespace duet {
namespace {

std::mutex inputs_mutex;
std::set<std::string>& inputs() {
    static std::set<std::string> set;
    return set;
}

// The path as it names a file: absolute, with symlinks resolved where they exist.
std::string canonical_name(const std::string& path) {
    std::error_code ec;
    auto p = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
    return ec ? path : p.string();
}

} // namespace

void note_input(const std::string& path) {
    std::lock_guard lock(inputs_mutex);
    inputs().insert(canonical_name(path));
}

void check_output_path(const std::string& path) {
    std::lock_guard lock(inputs_mutex);
    if (inputs().count(canonical_name(path)))
        throw Error(path + ": refusing to write over an input of this run (choose another output path)");
}

std::string read_file(const std::string& path, size_t limit) {
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw Error(path + ": cannot open: " + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) {
        ::close(fd);
        throw Error(path + ": cannot read: " + (S_ISDIR(st.st_mode) ? "it is a folder" : std::strerror(errno)));
    }
    if (S_ISREG(st.st_mode) && size_t(st.st_size) > limit) {
        ::close(fd);
        throw Error(path + ": file too large (" + std::to_string(st.st_size) + " bytes; the limit is " +
                    std::to_string(limit) + ")");
    }
    std::string bytes;
    if (S_ISREG(st.st_mode)) bytes.reserve(size_t(st.st_size));
    char buffer[1 << 16];
    for (;;) {
        ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            int e = errno;
            ::close(fd);
            throw Error(path + ": cannot read: " + std::strerror(e));
        }
        if (n == 0) break;
        if (bytes.size() + size_t(n) > limit) {
            ::close(fd);
            throw Error(path + ": file too large (the limit is " + std::to_string(limit) + " bytes)");
        }
        bytes.append(buffer, size_t(n));
    }
    ::close(fd);
    note_input(path);
    return bytes;
}

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
    check_output_path(path);
    temp_ = path + ".tmp-" + std::to_string(::getpid());
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) throw Error(path + ": cannot write: " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
    if (fd_ >= 0) {
        ::close(fd_);
        ::unlink(temp_.c_str());
    }
}

void AtomicFile::fail(int error) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    ::unlink(temp_.c_str());
    throw Error(path_ + ": cannot write: " + std::strerror(error));
}

void AtomicFile::write(std::string_view bytes) {
    if (fd_ < 0) throw Error(path_ + ": cannot write: the file is already closed");
    const char* data = bytes.data();
    size_t left = bytes.size();
    while (left > 0) {
        ssize_t n = ::write(fd_, data, left);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) fail(errno);
        data += n;
        left -= size_t(n);
    }
}

void AtomicFile::commit() {
    if (fd_ < 0) throw Error(path_ + ": cannot write: the file is already closed");
    if (::fsync(fd_) != 0) fail(errno);
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0 || ::rename(temp_.c_str(), path_.c_str()) != 0) {
        const int e = errno;
        ::unlink(temp_.c_str());
        throw Error(path_ + ": cannot write: " + std::strerror(e));
    }
}

void write_file_atomic(const std::string& path, std::string_view bytes) {
    AtomicFile file(path);
    file.write(bytes);
    file.commit();
}

} // namespace duet
