// Clips for the slides: `--record PATH` (and F9 in a window) writes the frames a run
// draws, at fixed 1/60 s steps, as
//   - PATH.mp4 or PATH.gif, through the ffmpeg program (found in PATH at run time;
//     raw RGBA frames are piped to it), or
//   - a numbered PNG sequence, PATH/frame-00000.png ... (PATH ending in '/', or an existing
//     folder; it must be empty or new: nothing in it is deleted or overwritten), each frame a
//     screenshot with its metadata (so --from opens it), written atomically.
// A clip is written by ffmpeg into a temporary file beside PATH, and renamed to PATH only once
// ffmpeg's exit status, its messages and the clip's frame count (ffprobe) say it is whole.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <sys/types.h>

#include "image/image.hpp"

namespace ms {

// The full path of `program` in PATH, "" when it is not there.
std::string findInPath(const std::string& program);

class Recorder {
public:
    static constexpr double kFps = 60.0;
    enum class Kind { Mp4, Gif, Pngs };
    // Kind of a --record PATH; throws UsageError for any other extension.
    static Kind kindOf(const std::string& path);
    // Everything that can be refused before the first frame: the extension, the folder (a
    // PNG folder must be empty or new), ffmpeg and ffprobe (RuntimeError when not installed).
    static void check(const std::string& path);

    // Starts the clip (ffmpeg is started, the PNG folder created); frames are `size`.
    Recorder(const std::string& path, glm::ivec2 size);
    ~Recorder();
    Recorder(const Recorder&) = delete;
    Recorder& operator=(const Recorder&) = delete;

    // One frame, RGBA top-down, `size` as given to the constructor.
    void add(const image::Image& frame, const image::Metadata& meta);
    // Ends the clip (waits for ffmpeg, checks it, renames the clip into place); throws
    // RuntimeError with the cause, the partial file removed, when ffmpeg failed.
    void close();

    const std::string& path() const { return path_; }
    Kind kind() const { return kind_; }
    glm::ivec2 size() const { return size_; }
    int frames() const { return frames_; }

private:
    std::string path_;
    Kind kind_;
    glm::ivec2 size_;
    int frames_ = 0;
    int pipe_ = -1;      // ffmpeg's stdin
    int errPipe_ = -1;   // ffmpeg's stderr, read without blocking
    std::string messages_;  // what ffmpeg said (its last line is the cause of a failure)
    std::string temp_;      // the file ffmpeg writes, renamed to path_ by close()
    pid_t ffmpeg_ = -1;
};

}  // namespace ms
