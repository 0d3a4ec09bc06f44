#include "app/chapters.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace ms {

namespace fs = std::filesystem;

const std::vector<ChapterInfo>& chapters() {
    static const std::vector<ChapterInfo> kChapters = {
#include "chapters.inc"
    };
    return kChapters;
}

int chapterIndex(const std::string& id) {
    const auto& all = chapters();
    for (size_t i = 0; i < all.size(); ++i)
        if (id == all[i].id) return int(i);
    return -1;
}

std::string binaryDir() {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string() : self.parent_path().string();
}

std::string chapterBinary(const std::string& id) {
    const std::string dir = binaryDir();
    if (dir.empty()) return "";
    // The build tree's name (build/bin/homogeneous), else the installed one (/usr/bin/mathsynth-homogeneous).
    for (const std::string& name : {id, id == "mathsynth" ? id : "mathsynth-" + id}) {
        const std::string path = dir + "/" + name;
        if (::access(path.c_str(), X_OK) == 0) return path;
    }
    return "";
}

std::string execNow(const ExecRequest& request) {
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(request.path.c_str()));
    for (const auto& a : request.args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(request.path.c_str(), argv.data());
    return std::strerror(errno);  // only on failure
}

}  // namespace ms
