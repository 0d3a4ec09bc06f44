// Clips for the slides: `--record PATH` (and F9 in a window) writes what a run shows, at a
// fixed rate: each of the clip's frames is the picture last drawn at its time, held while
// nothing is drawn (an idle window sleeps, a slow one draws 10 frames a second: the clip
// still lasts as long as the recording did). A window records in real time at 30 frames a
// second; offscreen the fixed clock's 1/60 s steps are the clip's frames, one for one. As
//   - PATH.mp4 or PATH.gif, through the ffmpeg program (found in PATH at run time;
//     raw RGBA frames are piped to it), or
//   - a numbered PNG sequence, PATH/frame-00000.png ... (PATH ending in '/', or an existing
//     folder; it must be empty or new: nothing in it is deleted or overwritten), each frame a
//     screenshot with its metadata (so --from opens it), written atomically.
// A clip is written by ffmpeg into a temporary file beside PATH, and renamed to PATH only once
// ffmpeg's exit status, its messages and the clip's frame count (ffprobe) say it is whole.
#pragma once

#include <glm/glm.hpp>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>
#include <sys/types.h>

#include "image/image.hpp"

namespace ms {

// The full path of `program` in PATH, "" when it is not there.
std::string findInPath(const std::string& program);

class Recorder {
public:
    static constexpr double kWindowFps = 30.0;     // real time: what ffmpeg keeps up with at 1080p
    static constexpr double kOffscreenFps = 60.0;  // the fixed clock's rate (App::kFixedStep)
    enum class Kind { Mp4, Gif, Pngs };
    // Kind of a --record PATH; throws UsageError for any other extension.
    static Kind kindOf(const std::string& path);
    // Everything that can be refused before the first frame: the extension, the folder (a
    // PNG folder must be empty or new), ffmpeg and ffprobe (RuntimeError when not installed).
    static void check(const std::string& path);

    // Starts the clip (ffmpeg is started, the PNG folder created); frames are `size`, `fps` a second.
    // The frames are written by a thread of the recorder's own, so that a window never waits for
    // the encoder: `realTime` (a window), when the encoder is behind by kMaxPending pictures, a
    // newer picture takes the place of the newest one waiting (the clip keeps its length, and
    // loses a picture in between); otherwise (offscreen) add() waits, and every picture is kept.
    Recorder(const std::string& path, glm::ivec2 size, double fps, bool realTime = false);
    ~Recorder();
    Recorder(const Recorder&) = delete;
    Recorder& operator=(const Recorder&) = delete;

    // The picture shown from `seconds` on (since the recording began; never decreasing), RGBA
    // top-down, `size` as given to the constructor: the clip's frames due before that time get
    // the picture shown until then (the first picture also fills the frames before it).
    void add(image::Image frame, image::Metadata meta, double seconds);
    // The frames due before `seconds` get the picture held: a window that sleeps calls it when
    // it wakes, so that the clip keeps pace without a single redraw.
    void advanceTo(double seconds);
    // Ends the clip at `seconds` (the held picture fills it up to then; waits for ffmpeg, checks
    // it, renames the clip into place); throws RuntimeError with the cause, the partial file
    // removed, when ffmpeg failed.
    void close(double seconds);

    const std::string& path() const { return path_; }
    Kind kind() const { return kind_; }
    glm::ivec2 size() const { return size_; }
    int frames() const { return frames_; }  // the clip's frames, once close() returned
    double fps() const { return fps_; }

private:
    struct Picture {
        image::Image image;
        image::Metadata meta;
        std::vector<std::uint8_t> png;  // encoded by the writer, once (a PNG sequence)
    };
    struct Pending {
        std::shared_ptr<Picture> picture;
        long count;  // the clip's frames that show it
    };
    static constexpr std::size_t kMaxPending = 8;  // distinct pictures waiting (8 MB each at 1080p)
    void writerLoop();
    void writeFrame(Picture& picture);  // the writer thread's: one frame of the clip
    void throwIfWriterFailed();
    void stopWriter(bool abandon);
    void finish();  // ffmpeg's end and the checks, without filling up to a time

    std::string path_;
    Kind kind_;
    glm::ivec2 size_;
    double fps_;
    bool realTime_;
    int frames_ = 0;                  // written (the writer's; read once it is joined)
    long due_ = 0;                    // handed to the writer (the main thread's)
    std::shared_ptr<Picture> held_;   // the picture on screen, null before the first
    std::deque<Pending> queue_;       // under mutex_, as are the four below
    bool stopping_ = false, abandon_ = false, writerFailed_ = false;
    std::string writerError_;
    std::mutex mutex_;
    std::condition_variable work_, room_;
    std::thread writer_;
    int pipe_ = -1;      // ffmpeg's stdin
    int errPipe_ = -1;   // ffmpeg's stderr, read without blocking
    std::string messages_;  // what ffmpeg said (its last line is the cause of a failure)
    std::string temp_;      // the file ffmpeg writes, renamed to path_ by close()
    pid_t ffmpeg_ = -1;
};

}  // namespace ms
