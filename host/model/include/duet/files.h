// duet/files.h: reading inputs and writing outputs safely.
//
// Outputs are written to a temporary file beside the target and renamed into place, so a
// failed or killed run never leaves a half-written file. Every file read through read_file()
// is remembered as an input, and writing over an input is refused.
#pragma once

#include <string>
#include <string_view>

namespace duet {

// The whole file as bytes. Throws duet::Error naming the path ("cannot open: No such file...").
// `limit` bounds the size read, with a clear error past it.
std::string read_file(const std::string& path, size_t limit = size_t(1) << 31);

// Marks a path as an input of this run (read_file does this itself).
void note_input(const std::string& path);

// Writes `bytes` to `path` atomically (temp file + fsync + rename). Creates no directories.
// Throws duet::Error when the path is an input of this run or cannot be written.
void write_file_atomic(const std::string& path, std::string_view bytes);

// The same for an output written piece by piece (a long song's BVH need not be one string in
// memory first): the pieces go to a temporary file beside `path`, which commit() renames into
// place; destroyed without commit() (an exception on the way), the temporary file is removed and
// `path` is untouched. Throws duet::Error as write_file_atomic does.
class AtomicFile {
public:
    explicit AtomicFile(const std::string& path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    void write(std::string_view bytes);
    void commit();

private:
    void fail(int error);  // closes, removes the temporary file, throws
    std::string path_, temp_;
    int fd_ = -1;
};

// Throws duet::Error if writing `path` would overwrite an input of this run.
void check_output_path(const std::string& path);

} // namespace duet
