// Reading a file the user named, bounded: a presets file, a shader, the UI font, a --from
// screenshot. Only a regular file is read (a folder, a FIFO, a device or a socket is refused
// at once: opened non-blocking, so a FIFO with no writer cannot hang the demo), and never
// more than the cap the caller gives (at most cap + 1 bytes are read, so /dev/zero behind a
// symbolic link or a file still growing cannot exhaust memory). Errors are one line naming
// the file and what is allowed; they are RuntimeError, a caller that reads a command-line
// argument turns them into UsageError.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace ms {

// A regular file opened for reading (O_RDONLY | O_NONBLOCK | O_CLOEXEC, then fstat).
// `what` names its role in messages, already translated ("presets file", "shader file").
class InputFile {
public:
    // Throws RuntimeError when `path` cannot be opened, is not a regular file, or is
    // larger than `maxBytes`.
    InputFile(const std::string& path, const std::string& what, std::uint64_t maxBytes);
    ~InputFile();
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;

    std::uint64_t size() const { return size_; }  // as fstat saw it when opened
    // Up to `n` bytes from `offset` into `out` (fewer at the end of the file); throws
    // RuntimeError naming the file on a read error.
    std::size_t readAt(std::uint64_t offset, void* out, std::size_t n) const;
    // The whole file; throws RuntimeError when it has grown past the cap since it was opened.
    std::string readAll() const;

private:
    std::string path_, what_;
    std::uint64_t maxBytes_ = 0, size_ = 0;
    int fd_ = -1;
};

// InputFile(path, what, maxBytes).readAll().
std::string readRegularFile(const std::string& path, const std::string& what, std::uint64_t maxBytes);

// "1.2 GB", "640 kB", "12 bytes" (decimal units, the language's decimal separator).
std::string byteSize(std::uint64_t bytes);

// `value` for an error message: its first `maxChars` characters (UTF-8 sequences kept whole)
// then "…" when it is longer, every control character, NUL and byte that is not valid UTF-8
// written as \xNN, so that a hostile value gives a short, printable, one-line message.
std::string excerpt(const std::string& value, std::size_t maxChars = 60);

}  // namespace ms
