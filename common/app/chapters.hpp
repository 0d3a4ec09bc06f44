// The six chapters as one table (generated from each demo's MATHSYNTH_DEMO line, see
// cmake/Chapters.cmake), and the standalone program's chapter switch: the running program is
// replaced (execv, same process) by the host, build/bin/mathsynth --chapter ID (or, where it is
// not built, the chosen chapter's binary), which opens where this window was.
#pragma once

#include <string>
#include <vector>

namespace ms {

struct ChapterInfo {
    const char* id;        // "transforms": the binary's name
    const char* title;     // msgid (translate with tr)
    const char* chapter;   // "1.2"
    const char* shaderDir; // "02_transforms"
    const char* summary;   // msgid
};

// In course order.
const std::vector<ChapterInfo>& chapters();
int chapterIndex(const std::string& id);  // -1 when unknown

// The folder of the running binary (/proc/self/exe), where the chapters' binaries lie side by side.
std::string binaryDir();
// The binary of chapter `id` beside the running one; "" when it is not there or not executable.
std::string chapterBinary(const std::string& id);

// A program to exec in place of this one once the window is closed (App::run has returned).
struct ExecRequest {
    std::string path;
    std::vector<std::string> args;  // argv[1..]
};

// execv's the request (argv[0] is the path); returns only on failure, with errno's text,
// for the caller to report in one line.
std::string execNow(const ExecRequest& request);

}  // namespace ms
