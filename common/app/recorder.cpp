#include "app/recorder.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/language.hpp"

namespace fs = std::filesystem;
using ms::i18n::format;

namespace ms {

namespace {
bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string framePath(const std::string& folder, int i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%05d.png", i);
    return (fs::path(folder) / name).string();
}

// "frame-00000.png and 99 more": what a folder holds, for the refusal (sorted: the same words each run).
std::string contentsOf(const fs::path& folder) {
    std::error_code ec;
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(folder, ec)) names.push_back(e.path().filename().string());
    if (names.empty()) return "";
    std::sort(names.begin(), names.end());
    if (names.size() == 1) return names[0];
    return format(_("{1} and {2} more"), {names[0], std::to_string(names.size() - 1)});
}

// ffmpeg's messages since the last call (its stderr is a non-blocking pipe).
void drain(int fd, std::string& into) {
    char buf[4096];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n > 0) into.append(buf, size_t(n));
        if (n > 0 && into.size() > 65536) into.erase(0, into.size() - 65536);  // the last lines are the cause
        if (n > 0 || (n < 0 && errno == EINTR)) continue;
        return;
    }
}

// The line of ffmpeg's messages that says why, the temporary file's name replaced by the clip's:
// the last one naming a system error (on a full disk ffmpeg says "No space left on device", then
// "Error initializing output stream 0:0 --"), else the last non-empty line.
std::string lastLine(std::string text, const std::string& temp, const std::string& path) {
    for (size_t at; (at = text.find(temp)) != std::string::npos;) text.replace(at, temp.size(), path);
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line, '\n');) {
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
        if (const size_t cr = line.find_last_of('\r'); cr != std::string::npos)
            line.erase(0, cr + 1);  // progress lines
        if (!line.empty()) lines.push_back(line);
    }
    for (auto it = lines.rbegin(); it != lines.rend(); ++it)
        for (int error : {ENOSPC, EDQUOT, EFBIG, EIO, EACCES, EROFS})
            if (it->find(std::strerror(error)) != std::string::npos) return *it;
    return lines.empty() ? std::string() : lines.back();
}

// The video packets ffprobe counts in `file` (no decoding), -1 when it cannot tell.
long countFrames(const std::string& ffprobe, const std::string& file) {
    int fds[2];
    if (::pipe(fds) != 0) return -1;
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        return -1;
    }
    if (pid == 0) {
        ::dup2(fds[1], 1);
        ::close(fds[0]);
        ::close(fds[1]);
        const char* argv[] = {
            ffprobe.c_str(),          "-v",  "error",   "-select_streams", "v:0",  "-count_packets", "-show_entries",
            "stream=nb_read_packets", "-of", "csv=p=0", file.c_str(),      nullptr};
        ::execv(ffprobe.c_str(), const_cast<char* const*>(argv));
        _exit(127);
    }
    ::close(fds[1]);
    std::string out;
    char buf[256];
    for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) != 0;) {
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) break;
        out.append(buf, size_t(n));
    }
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || out.empty() || out[0] < '0' || out[0] > '9') return -1;
    return std::strtol(out.c_str(), nullptr, 10);
}
}  // namespace

std::string findInPath(const std::string& program) {
    const char* path = std::getenv("PATH");
    if (!path) return "";
    std::string dirs = path;
    size_t from = 0;
    while (from <= dirs.size()) {
        const size_t to = std::min(dirs.find(':', from), dirs.size());
        const std::string dir = dirs.substr(from, to - from);
        if (!dir.empty()) {
            const std::string candidate = dir + "/" + program;
            if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate;
        }
        from = to + 1;
    }
    return "";
}

// A folder is a folder only when it says so (a trailing /) or already is one: `--record clip`
// (a forgotten extension) is refused instead of growing a folder named clip.
Recorder::Kind Recorder::kindOf(const std::string& path) {
    if (endsWith(path, ".mp4")) return Kind::Mp4;
    if (endsWith(path, ".gif")) return Kind::Gif;
    std::error_code ec;
    if (!path.empty() && (path.back() == '/' || fs::is_directory(path, ec))) return Kind::Pngs;
    throw UsageError(format(_("bad value '{1}' for --record: allowed a .mp4 or .gif file, or a folder for PNG frames "
                              "(ending in /, or an existing folder)"),
                            {path}));
}

void Recorder::check(const std::string& path) {
    if (path.empty())
        throw UsageError(_("empty value for --record: allowed a .mp4 or .gif file, or a folder ending in /"));
    const Kind kind = kindOf(path);
    const fs::path p = fs::absolute(path);
    const fs::path parent =
        kind == Kind::Pngs ? (path.back() == '/' ? p.parent_path().parent_path() : p.parent_path()) : p.parent_path();
    std::error_code ec;
    if (!fs::is_directory(parent, ec))
        throw UsageError(format(_("cannot record to {1}: folder {2} does not exist"), {path, parent.string()}));
    if (kind == Kind::Pngs) {
        if (fs::exists(p, ec) && !fs::is_directory(p, ec))
            throw UsageError(format(_("cannot record a PNG sequence into {1}: it is a file, not a folder"), {path}));
        // The frames of an earlier clip (or anything else) stay the user's: never mixed, never deleted.
        if (const std::string there = fs::is_directory(p, ec) ? contentsOf(p) : ""; !there.empty())
            throw UsageError(format(
                _("cannot record into {1}: the folder is not empty (it holds {2}); allowed an empty or a new folder"),
                {path, there}));
        return;
    }
    if (fs::is_directory(p, ec)) throw UsageError(format(_("cannot record {1}: it is a folder"), {path}));
    if (findInPath("ffmpeg").empty() || findInPath("ffprobe").empty())
        throw RuntimeError(format(_("cannot record {1}: the ffmpeg program is not installed (not in PATH); install it "
                                    "(apt-get install ffmpeg) or record PNG frames into a folder (--record DIR/)"),
                                  {path}));
}

Recorder::Recorder(const std::string& path, glm::ivec2 size, double fps, bool realTime)
    : path_(path), kind_(kindOf(path)), size_(size), fps_(fps), realTime_(realTime) {
    check(path);
    if (kind_ == Kind::Pngs) {
        std::error_code ec;
        fs::create_directories(path, ec);
        if (ec) throw RuntimeError(format(_("cannot create folder {1}: {2}"), {path, ec.message()}));
        writer_ = std::thread(&Recorder::writerLoop, this);
        return;
    }
    // ffmpeg writes a temporary file beside the clip; close() checks it and renames it.
    temp_ = makeTempFileBeside(path);
    const std::string ffmpeg = findInPath("ffmpeg");
    const std::string sizeText = std::to_string(size.x) + "x" + std::to_string(size.y);
    char rate[32];
    std::snprintf(rate, sizeof rate, "%g", fps);
    std::vector<std::string> args = {ffmpeg, "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
                                     "-f",   "rawvideo", "-pix_fmt",     "rgba",      "-s",    sizeText,
                                     "-r",   rate,       "-i",           "-"};
    if (kind_ == Kind::Mp4) {
        // H.264 in yuv420p plays everywhere (slides, browsers); it needs even sizes.
        // x264's veryfast keeps up with a full-screen window in real time on a laptop (the
        // frames a window holds repeat, and cost it almost nothing); crf 18 keeps the quality.
        for (const char* a : {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset", "veryfast", "-crf",
                              "18", "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4"})
            args.emplace_back(a);
    } else {
        // GIF delays are in 1/100 s: 30 frames a second at most keeps the clip's speed; one
        // palette for the whole clip (two passes in one filter graph).
        args.emplace_back("-vf");
        args.emplace_back(std::string(fps > 30.0 ? "fps=30," : "") +
                          "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=bayer:bayer_scale=3");
        for (const char* a : {"-loop", "0", "-f", "gif"}) args.emplace_back(a);
    }
    args.push_back(temp_);

    int fds[2], errFds[2];
    if (::pipe(fds) != 0) {
        ::unlink(temp_.c_str());
        throw RuntimeError(format(_("cannot start ffmpeg: {1}"), {std::strerror(errno)}));
    }
    if (::pipe(errFds) != 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        ::unlink(temp_.c_str());
        throw RuntimeError(format(_("cannot start ffmpeg: {1}"), {std::strerror(errno)}));
    }
    std::signal(SIGPIPE, SIG_IGN);  // ffmpeg stopping is an error reported by write(), not a signal
    std::signal(SIGXFSZ, SIG_IGN);  // over a file-size limit ffmpeg (which inherits this) gets EFBIG and says so
    const pid_t pid = ::fork();
    if (pid < 0) {
        for (int fd : {fds[0], fds[1], errFds[0], errFds[1]}) ::close(fd);
        ::unlink(temp_.c_str());
        throw RuntimeError(format(_("cannot start ffmpeg: {1}"), {std::strerror(errno)}));
    }
    if (pid == 0) {
        ::dup2(fds[0], 0);
        ::dup2(errFds[1], 2);
        for (int fd : {fds[0], fds[1], errFds[0], errFds[1]}) ::close(fd);
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(ffmpeg.c_str(), argv.data());
        _exit(127);
    }
    ::close(fds[0]);
    ::close(errFds[1]);
    ::fcntl(errFds[0], F_SETFL, O_NONBLOCK);
    ::fcntl(fds[1], F_SETFD, FD_CLOEXEC);  // a second recorder's ffmpeg must not hold this one's stdin open
    ::fcntl(errFds[0], F_SETFD, FD_CLOEXEC);
    pipe_ = fds[1];
    errPipe_ = errFds[0];
    ffmpeg_ = pid;
    writer_ = std::thread(&Recorder::writerLoop, this);
}

// Destroyed without close() (the run failed, or a window's recording broke): the clip is not
// finished, so nothing is renamed into place and the temporary file goes.
Recorder::~Recorder() {
    stopWriter(true);
    if (ffmpeg_ < 0) return;
    if (pipe_ >= 0) ::close(pipe_);
    int status = 0;
    while (::waitpid(ffmpeg_, &status, 0) < 0 && errno == EINTR) {
    }
    if (errPipe_ >= 0) ::close(errPipe_);
    if (!temp_.empty()) ::unlink(temp_.c_str());
}

void Recorder::add(image::Image frame, image::Metadata meta, double seconds) {
    if (frame.width != size_.x || frame.height != size_.y)
        throw RuntimeError(format(_("recording {1} stopped: the frame size changed from {2} to {3}"),
                                  {path_, std::to_string(size_.x) + "x" + std::to_string(size_.y),
                                   std::to_string(frame.width) + "x" + std::to_string(frame.height)}));
    if (held_) advanceTo(seconds);  // the picture shown until now fills the clip up to now
    held_ = std::make_shared<Picture>(Picture{std::move(frame), std::move(meta), {}});
}

// Frame k of the clip is due at k / fps: every frame due strictly before `seconds` goes to the
// writer (the small tolerance keeps the offscreen clock's k / 60 from counting frame k as due
// before it). Repeats of one picture are one entry and a count: holding costs nothing here.
void Recorder::advanceTo(double seconds) {
    throwIfWriterFailed();
    if (!held_) return;  // nothing drawn yet: the first picture will fill these frames
    const long n = long(std::ceil(seconds * fps_ - 1e-3)) - due_;
    if (n <= 0) return;
    std::unique_lock<std::mutex> lock(mutex_);
    if (!queue_.empty() && queue_.back().picture == held_) {
        queue_.back().count += n;
    } else if (queue_.size() >= kMaxPending && realTime_) {
        // The encoder is behind: a window must not wait for it, and the clip must keep its
        // length, so the newest waiting picture gives way to this one (its frames become this one's).
        queue_.back().picture = held_;
        queue_.back().count += n;
    } else {
        room_.wait(lock,
                   [&] { return queue_.size() < kMaxPending || writerFailed_; });  // offscreen: every picture kept
        queue_.push_back({held_, n});
    }
    due_ += n;
    work_.notify_one();
}

// The writer thread: the queued pictures, each as many times as it was due, into ffmpeg's pipe
// or the PNG folder. A failure is kept for the main thread (throwIfWriterFailed).
void Recorder::writerLoop() {
    for (;;) {
        std::shared_ptr<Picture> picture;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            work_.wait(lock, [&] { return !queue_.empty() || stopping_; });
            if (queue_.empty() || abandon_) return;
            picture = queue_.front().picture;
            if (--queue_.front().count == 0) {
                queue_.pop_front();
                room_.notify_all();
            }
        }
        try {
            writeFrame(*picture);
        } catch (const std::exception& e) {
            std::lock_guard<std::mutex> lock(mutex_);
            writerError_ = e.what();
            writerFailed_ = true;
            queue_.clear();
            room_.notify_all();
            return;
        }
    }
}

void Recorder::throwIfWriterFailed() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!writerFailed_) return;
    }
    stopWriter(false);
    finish();  // throws with ffmpeg's own words when it has any
    throw RuntimeError(writerError_);
}

// Ends the writer thread: after the frames queued (close), or at once (abandon: the clip is dropped).
void Recorder::stopWriter(bool abandon) {
    if (!writer_.joinable()) return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
        abandon_ = abandon;
    }
    work_.notify_all();
    writer_.join();
}

// One frame of the clip. A PNG is encoded once however many frames repeat it (an idle window's
// second of clip is 30 copies of one file, not 30 encodings).
void Recorder::writeFrame(Picture& picture) {
    if (kind_ == Kind::Pngs) {
        const std::string path = framePath(path_, frames_);
        if (picture.png.empty()) picture.png = image::encodePng(path, picture.image, picture.meta);
        writeFileAtomic(path, std::string_view(reinterpret_cast<const char*>(picture.png.data()), picture.png.size()));
    } else {
        const std::uint8_t* data = picture.image.rgba.data();
        size_t left = picture.image.rgba.size();
        while (left > 0) {
            const ssize_t n = ::write(pipe_, data, left);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0)
                throw RuntimeError(
                    format(_("recording {1}: ffmpeg stopped reading frames ({2})"), {path_, std::strerror(errno)}));
            data += n;
            left -= size_t(n);
        }
        drain(errPipe_, messages_);
    }
    ++frames_;
}

// ffmpeg can print "No space left on device" and still exit 0 with a truncated clip: its exit
// status, its messages and the frames in the file are all checked before the clip gets its name.
void Recorder::close(double seconds) {
    advanceTo(seconds);
    stopWriter(false);  // every frame queued is written first
    throwIfWriterFailed();
    finish();
}

void Recorder::finish() {
    if (ffmpeg_ < 0) return;
    if (pipe_ >= 0) ::close(pipe_);
    pipe_ = -1;
    int status = 0;
    while (::waitpid(ffmpeg_, &status, 0) < 0 && errno == EINTR) {
    }
    ffmpeg_ = -1;
    drain(errPipe_, messages_);
    ::close(errPipe_);
    errPipe_ = -1;
    const std::string temp = std::exchange(temp_, std::string());
    auto fail = [&](const std::string& cause) {
        ::unlink(temp.c_str());
        throw RuntimeError(format(_("cannot write {1}: {2}"), {path_, cause}));
    };
    const std::string said = lastLine(messages_, temp, path_);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        fail(format(_("ffmpeg failed (exit status {1}): {2}"),
                    {std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1), said}));
    if (!said.empty()) fail(format(_("ffmpeg said: {1}"), {said}));
    // GIF: 30 frames a second from 60, so one clip frame for every two piped (the first included).
    const long expected = kind_ == Kind::Gif && fps_ > 30.0 ? (frames_ + 1) / 2 : frames_;
    const long found = countFrames(findInPath("ffprobe"), temp);
    if (found != expected)
        fail(format(_("the clip holds {1} frames, {2} were expected (ffprobe)"),
                    {std::to_string(found), std::to_string(expected)}));
    try {
        commitTempFile(temp, path_);
    } catch (const RuntimeError&) {
        ::unlink(temp.c_str());
        throw;
    }
}

}  // namespace ms
