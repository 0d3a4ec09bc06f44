// The teacher's own steps: a plain-text presets file, loaded after a demo's built-in
// presets and stepped through the same way (PageUp/PageDown, --preset NAME). Ctrl+S in a
// window appends the current state to it. The values use the --set syntax, one a line:
//
//   # my steps for the lecture of 12 March
//   [mine 1]
//   euler_deg=0,90,0
//   camera_yaw=40
//
// A [NAME] line starts a preset (its name is also its title); NAME=VALUE lines give the
// values that differ from the defaults; '#' starts a comment line; blank lines are ignored.
// Two keys are not parameters: `title = ...` (one line for the panel, --list-presets) and
// `caption = ...` (what the class should notice, lecture mode). The demos' own presets are such a
// file too (demos/NN_topic/presets.ini): their titles and captions are msgids, extracted by po/.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/params.hpp"

namespace ms {

// $XDG_CONFIG_HOME/mathsynth/ID.presets, else ~/.config/mathsynth/ID.presets.
std::string defaultPresetsPath(const std::string& demoId);

// Reads and checks a presets file against `params` (every value parsed and range-checked
// as --set would; a name may not repeat a built-in or an earlier preset). Throws
// UsageError "FILE:LINE: what was wrong; allowed ..." for the first mistake. The
// parameters are left at their defaults.
std::vector<Preset> readPresetsFile(const std::string& path, Params& params);

// A demo's own presets (demos/NN_topic/presets.ini, found through config::kDemoDir): read as
// readPresetsFile does, but a mistake or a missing file is the program's (RuntimeError: the demo
// cannot open without its presets), not the command line's.
std::vector<Preset> readDemoPresets(const std::string& path, Params& params);

// The current values of `params` that differ from the defaults, as a preset's lines; a parameter
// the demo rewrites from the others (Param::follows) is left out: applying them reopens the state.
std::vector<std::pair<std::string, std::string>> currentValues(const Params& params);
// The [NAME] headers of a presets file's text: the names another window may have saved since
// this one loaded the file (its values were checked when it loaded; only the names matter here).
std::vector<Preset> presetNamesIn(const std::string& text);

// Ctrl+S: adds "[name]" and its values at the end of the file, creating its folder and the file
// (with a header comment naming the demo) when they do not exist. Two windows may save at once:
// under an exclusive lock (flock on the file's folder) the file is read again, the name checked
// against the presets already in it and `known`, and the whole file written atomically
// (core/atomic_file), so it always loads. A taken name becomes the next free "mine N" when
// `numberIfTaken` (the name was our suggestion), else is refused. Returns the name saved under;
// throws RuntimeError naming the path and the cause.
std::string savePreset(const std::string& path, const std::string& demoId, const Preset& preset,
                       const std::vector<Preset>& known, bool numberIfTaken);

// savePreset with no name renumbered.
void appendPreset(const std::string& path, const std::string& demoId, const Preset& preset);

// Why `name` cannot name a new preset ("" when it can): empty, a bracket or a line break in
// it, or already taken by one of `presets`.
std::string presetNameProblem(const std::string& name, const std::vector<Preset>& presets);

// "mine 1", "mine 2", ... ("perso 1" in French: the name stored is the one the user saw):
// the first that no preset has.
std::string nextPresetName(const std::vector<Preset>& presets);

}  // namespace ms
