// `--from shot.png`: the state a screenshot records in its PNG metadata (common/image
// writes it: demo, preset, language, time, every param.NAME), read back so that a demo
// starts in exactly that state. A teacher posts a PNG; a student opens that very state.
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ms {

struct ShotState {
    std::string preset;                                         // "" when the shot had none
    std::string language;                                       // "fr", "en"
    std::string theme;                                          // "dark", "light", "contrast"; "" in older shots
    std::optional<double> time;                                 // the animation clock
    glm::ivec2 size{0};                                         // the PNG's size
    bool noUi = false;                                          // the panel was hidden
    std::optional<float> uiScale;                               // when the shot records it
    std::vector<std::pair<std::string, std::string>> params;    // NAME, VALUE in file order
};

// Throws UsageError (one line) when the file is missing, is not a PNG, has no mathsynth
// metadata, or comes from another demo than `demoId`.
ShotState readShotState(const std::string& path, const std::string& demoId);

}  // namespace ms
