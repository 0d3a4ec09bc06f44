// Ctrl+S's write of a preset into the teacher's presets file (app/preset_file.hpp): under a lock
// on its folder, read again, then replaced atomically. Native only: the browser writes no file.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/preset_file.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/language.hpp"
#include "core/read_file.hpp"

namespace fs = std::filesystem;
using ms::i18n::format;

namespace ms {

namespace {
// An exclusive flock on the presets file's folder, released when destroyed: the folder, not the
// file, because the atomic write replaces the file (a lock on the old one would guard nothing).
class FolderLock {
public:
    FolderLock(const fs::path& folder, const std::string& path)
        : fd_(::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
        if (fd_ < 0 || ::flock(fd_, LOCK_EX) != 0) {
            const int err = errno;
            if (fd_ >= 0) ::close(fd_);
            throw RuntimeError(format(_("cannot write {1}: {2}"), {path, errnoText(err)}));
        }
    }
    ~FolderLock() { ::close(fd_); }  // closing releases the lock
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;

private:
    int fd_;
};
}  // namespace

std::string savePreset(const std::string& path, const std::string& demoId, const Preset& preset,
                       const std::vector<Preset>& known, bool numberIfTaken) {
    std::error_code ec;
    const fs::path p(path);
    const fs::path folder = p.has_parent_path() ? p.parent_path() : fs::path(".");
    fs::create_directories(folder, ec);
    if (ec) throw RuntimeError(format(_("cannot create folder {1}: {2}"), {folder.string(), ec.message()}));
    const FolderLock lock(folder, path);
    std::string text;
    if (fs::exists(p, ec)) {
        if (!fs::is_regular_file(p, ec))
            throw RuntimeError(format(_("cannot write presets file {1}: it is not a regular file"), {path}));
        std::ifstream in(path, std::ios::binary);
        std::ostringstream all;
        all << in.rdbuf();
        if (!in && !in.eof())
            throw RuntimeError(format(_("cannot read presets file {1}: it does not exist or is not readable"), {path}));
        text = all.str();
    }
    std::vector<Preset> taken = known;
    for (Preset& n : presetNamesIn(text)) taken.push_back(std::move(n));
    std::string name = preset.name;
    if (!presetNameProblem(name, taken).empty()) {
        if (!numberIfTaken)
            throw RuntimeError(format(_("cannot save into {1}: {2}"), {path, presetNameProblem(name, taken)}));
        name = nextPresetName(taken);  // another window saved "mine 1" meanwhile: this one is "mine 2"
    }
    if (text.empty())
        text = "# mathsynth presets for " + demoId +
               ": [NAME] starts a preset, NAME=VALUE lines as --set takes them\n" + "# (see " + demoId +
               " --list-params), # starts a comment. Loaded after the built-in presets.\n";
    else if (text.back() != '\n')
        text += '\n';
    text += "\n[" + name + "]\n";
    for (const auto& [k, v] : preset.values) text += k + "=" + v + "\n";
    writeFileAtomic(path, text);
    return name;
}

void appendPreset(const std::string& path, const std::string& demoId, const Preset& preset) {
    savePreset(path, demoId, preset, {}, false);
}

}  // namespace ms
