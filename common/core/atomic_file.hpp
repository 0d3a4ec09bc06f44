// Every file a run leaves behind (screenshots, --report, presets, recorded frames and clips)
// is written the one way that cannot leave a truncated file under the user's name: into a
// temporary file beside the target (same folder, so the rename cannot cross filesystems),
// every write, the fsync and the close checked, then renamed over the target. On any failure
// the temporary file is removed and RuntimeError names the file and the cause
// ("cannot write out.png: No space left on device"); the target is as it was.
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace ms {

// Replaces (or creates) `path` with `bytes`.
void writeFileAtomic(const std::string& path, std::string_view bytes);

// Writes `bytes` under the first of candidate(1), candidate(2), ... that does not exist yet and
// returns that name; never replaces a file, even one that appears while writing (the final
// step is a link/rename that fails when the name is taken).
std::string writeFileNew(const std::function<std::string(int)>& candidate, std::string_view bytes);

// "stem.ext" for i = 1, "stem-2.ext", "stem-3.ext"... : the names writeFileNew tries for F12.
std::string numberedName(const std::string& stem, const std::string& ext, int i);

// A temporary file beside `target` for a writer that is not ours (ffmpeg): created empty with
// O_EXCL under a name no other process uses; the caller renames it with commitTempFile or
// removes it.
std::string makeTempFileBeside(const std::string& target);
// fsyncs `temp` and renames it over `target` (RuntimeError naming `target` and the cause).
void commitTempFile(const std::string& temp, const std::string& target);

// "No space left on device" and the like: the C library's words for errno `err`.
std::string errnoText(int err);

}  // namespace ms
