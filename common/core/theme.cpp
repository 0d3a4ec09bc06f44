#include "core/theme.hpp"

namespace ms::theme {

namespace {

// Dark: ImGui's dark style made opaque over its window colour (0.06), with the secondary and
// disabled greys raised to 7:1 and the hovered / pressed blues darkened so white stays 7:1 on them.
// The axes: an Okabe–Ito-like orange, bluish green and sky blue instead of red, green, blue
// (red and green are one olive for a deuteranope; the blue k faded on a lit projector).
const Theme kDark{
    Id::Dark, "dark",
    {0.11f, 0.12f, 0.14f}, {0.16f, 0.17f, 0.20f}, glm::vec3(0.32f), glm::vec3(0.48f),
    {{1.0f, 0.55f, 0.1f}, {0.2f, 0.9f, 0.7f}, {0.6f, 0.65f, 1.0f}},
    {0.0f, 0.0f, 0.0f, 150.0f / 255.0f},
    false,
    glm::vec3(1.0f), {0.7f, 0.7f, 0.72f}, glm::vec3(0.68f),
    {0.55f, 0.8f, 1.0f}, {1.0f, 0.85f, 0.45f}, {1.0f, 0.75f, 0.3f},
    glm::vec3(0.06f), glm::vec3(0.08f), {0.43f, 0.43f, 0.5f},
    {0.114f, 0.184f, 0.287f}, {0.14f, 0.27f, 0.43f}, {0.16f, 0.31f, 0.50f},
    {0.14f, 0.27f, 0.43f}, {0.16f, 0.31f, 0.50f}, {0.19f, 0.33f, 0.54f},
    {0.12f, 0.22f, 0.34f}, {0.16f, 0.31f, 0.50f}, {0.19f, 0.33f, 0.54f},
    {0.2f, 0.34f, 0.56f}, {0.26f, 0.59f, 0.98f},
    {0.42f, 0.30f, 0.06f},
    {0.0f, 0.0f, 0.0f, 200.0f / 255.0f},
    false, false,
};

// Light, for a bright room: near-black text on off-white, darker, saturated axes.
const Theme kLight{
    Id::Light, "light",
    {0.93f, 0.93f, 0.91f}, {0.86f, 0.86f, 0.84f}, glm::vec3(0.74f), glm::vec3(0.55f),
    {{0.85f, 0.3f, 0.0f}, {0.0f, 0.55f, 0.45f}, {0.3f, 0.15f, 0.8f}},
    {1.0f, 1.0f, 1.0f, 0.8f},
    true,
    {0.05f, 0.05f, 0.08f}, {0.22f, 0.22f, 0.25f}, glm::vec3(0.30f),
    {0.0f, 0.25f, 0.55f}, {0.45f, 0.25f, 0.0f}, {0.55f, 0.15f, 0.0f},
    {0.97f, 0.97f, 0.96f}, glm::vec3(1.0f), {0.55f, 0.55f, 0.6f},
    {0.87f, 0.89f, 0.93f}, {0.78f, 0.84f, 0.94f}, {0.70f, 0.79f, 0.95f},
    {0.80f, 0.86f, 0.95f}, {0.70f, 0.80f, 0.95f}, {0.60f, 0.74f, 0.95f},
    {0.80f, 0.86f, 0.95f}, {0.70f, 0.80f, 0.95f}, {0.60f, 0.74f, 0.95f},
    {0.55f, 0.68f, 0.90f}, {0.0f, 0.3f, 0.7f},
    {0.98f, 0.85f, 0.55f},
    {1.0f, 1.0f, 1.0f, 0.94f},
    true, false,
};

// High contrast: white and yellow on black, outlined widgets, the brightest axes.
const Theme kContrast{
    Id::Contrast, "contrast",
    glm::vec3(0.0f), glm::vec3(0.06f), glm::vec3(0.45f), glm::vec3(0.68f),
    {{1.0f, 0.55f, 0.1f}, {0.2f, 1.0f, 0.75f}, {0.65f, 0.65f, 1.0f}},
    {0.0f, 0.0f, 0.0f, 0.85f},
    true,
    glm::vec3(1.0f), glm::vec3(0.9f), glm::vec3(0.8f), {0.4f, 0.85f, 1.0f}, {1.0f, 0.9f, 0.2f}, {1.0f, 0.7f, 0.2f},
    glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(1.0f),
    {0.08f, 0.08f, 0.16f}, {0.16f, 0.16f, 0.32f}, {0.22f, 0.22f, 0.44f},
    {0.12f, 0.12f, 0.25f}, {0.2f, 0.2f, 0.4f}, {0.25f, 0.25f, 0.5f},
    {0.12f, 0.12f, 0.25f}, {0.2f, 0.2f, 0.4f}, {0.25f, 0.25f, 0.5f},
    {0.3f, 0.3f, 0.55f}, {1.0f, 0.9f, 0.2f},
    {0.4f, 0.3f, 0.0f},
    {0.0f, 0.0f, 0.0f, 0.92f},
    false, true,
};

}  // namespace

const Theme& get(Id id) {
    switch (id) {
        case Id::Light: return kLight;
        case Id::Contrast: return kContrast;
        case Id::Dark: break;
    }
    return kDark;
}

std::optional<Id> parse(const std::string& code) {
    for (Id id : {Id::Dark, Id::Light, Id::Contrast})
        if (code == get(id).code) return id;
    return std::nullopt;
}

Id next(Id id) { return id == Id::Dark ? Id::Light : id == Id::Light ? Id::Contrast : Id::Dark; }

}  // namespace ms::theme
