#include "app/recorder.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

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

// An old recording's frames in the folder would mix with the new ones.
void removeOldFrames(const fs::path& folder) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(folder, ec)) {
        const std::string n = e.path().filename().string();
        if (n.size() == 15 && n.rfind("frame-", 0) == 0 && endsWith(n, ".png")) fs::remove(e.path(), ec);
    }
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

Recorder::Kind Recorder::kindOf(const std::string& path) {
    if (endsWith(path, ".mp4")) return Kind::Mp4;
    if (endsWith(path, ".gif")) return Kind::Gif;
    if (path.empty() || path.back() == '/' || fs::path(path).extension().empty()) return Kind::Pngs;
    throw UsageError(format(_("bad value '{1}' for --record: allowed a .mp4 or .gif file, or a folder for a PNG sequence (ending in / or without an extension)"),
                            {path}));
}

void Recorder::check(const std::string& path) {
    if (path.empty()) throw UsageError(_("empty value for --record: allowed a .mp4 or .gif file, or a folder ending in /"));
    const Kind kind = kindOf(path);
    const fs::path p = fs::absolute(path);
    const fs::path parent = kind == Kind::Pngs ? (path.back() == '/' ? p.parent_path().parent_path() : p.parent_path()) : p.parent_path();
    std::error_code ec;
    if (!fs::is_directory(parent, ec))
        throw UsageError(format(_("cannot record to {1}: folder {2} does not exist"), {path, parent.string()}));
    if (kind == Kind::Pngs) {
        if (fs::exists(p, ec) && !fs::is_directory(p, ec))
            throw UsageError(format(_("cannot record a PNG sequence into {1}: it is a file, not a folder"), {path}));
    } else if (findInPath("ffmpeg").empty()) {
        throw RuntimeError(format(_("cannot record {1}: the ffmpeg program is not installed (not in PATH); install it (apt-get install ffmpeg) or record PNG frames into a folder (--record DIR/)"),
                                  {path}));
    }
}

Recorder::Recorder(const std::string& path, glm::ivec2 size) : path_(path), kind_(kindOf(path)), size_(size) {
    check(path);
    if (kind_ == Kind::Pngs) {
        std::error_code ec;
        fs::create_directories(path, ec);
        if (ec) throw RuntimeError(format(_("cannot create folder {1}: {2}"), {path, ec.message()}));
        removeOldFrames(path);
        return;
    }
    const std::string ffmpeg = findInPath("ffmpeg");
    const std::string sizeText = std::to_string(size.x) + "x" + std::to_string(size.y);
    const std::string rate = "60";
    std::vector<std::string> args = {ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgba",
                                     "-s", sizeText, "-r", rate, "-i", "-"};
    if (kind_ == Kind::Mp4) {
        // H.264 in yuv420p plays everywhere (slides, browsers); it needs even sizes.
        for (const char* a : {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset", "medium", "-crf", "18",
                              "-pix_fmt", "yuv420p", "-movflags", "+faststart"})
            args.emplace_back(a);
    } else {
        // GIF delays are in 1/100 s: 30 frames a second keeps the clip's speed; one
        // palette for the whole clip (two passes in one filter graph).
        for (const char* a : {"-vf", "fps=30,split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=bayer:bayer_scale=3",
                              "-loop", "0"})
            args.emplace_back(a);
    }
    args.push_back(path);

    int fds[2];
    if (::pipe(fds) != 0) throw RuntimeError(format(_("cannot start ffmpeg: {1}"), {std::strerror(errno)}));
    std::signal(SIGPIPE, SIG_IGN);  // ffmpeg stopping is an error reported by write(), not a signal
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        throw RuntimeError(format(_("cannot start ffmpeg: {1}"), {std::strerror(errno)}));
    }
    if (pid == 0) {
        ::dup2(fds[0], 0);
        ::close(fds[0]);
        ::close(fds[1]);
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(ffmpeg.c_str(), argv.data());
        _exit(127);
    }
    ::close(fds[0]);
    pipe_ = fds[1];
    ffmpeg_ = pid;
}

Recorder::~Recorder() {
    try {
        close();
    } catch (...) {
        // Destroyed while unwinding from another error: that error is the one to report.
    }
}

void Recorder::add(const image::Image& frame, const image::Metadata& meta) {
    if (frame.width != size_.x || frame.height != size_.y)
        throw RuntimeError(format(_("recording {1} stopped: the frame size changed from {2} to {3}"),
                                  {path_, std::to_string(size_.x) + "x" + std::to_string(size_.y),
                                   std::to_string(frame.width) + "x" + std::to_string(frame.height)}));
    if (kind_ == Kind::Pngs) {
        image::writePng(framePath(path_, frames_), frame, meta);
    } else {
        const std::uint8_t* data = frame.rgba.data();
        size_t left = frame.rgba.size();
        while (left > 0) {
            const ssize_t n = ::write(pipe_, data, left);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                const std::string why = std::strerror(errno);
                close();  // reports ffmpeg's exit status when it has one
                throw RuntimeError(format(_("recording {1}: ffmpeg stopped reading frames ({2})"), {path_, why}));
            }
            data += n;
            left -= size_t(n);
        }
    }
    ++frames_;
}

void Recorder::close() {
    if (ffmpeg_ < 0) return;
    if (pipe_ >= 0) ::close(pipe_);
    pipe_ = -1;
    int status = 0;
    while (::waitpid(ffmpeg_, &status, 0) < 0 && errno == EINTR) {
    }
    ffmpeg_ = -1;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw RuntimeError(format(_("ffmpeg failed to write {1} (exit status {2}); its messages are above"),
                                  {path_, std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1)}));
}

}  // namespace ms
