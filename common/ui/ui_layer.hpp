// Dear ImGui glue: context, the UI font (Latin-1, Greek and the mathematical
// symbols the course uses), the GLFW platform backend in a window, a headless
// frame source offscreen, and the renderer on mathsynth's GL loader.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "geometry/gizmos.hpp"

namespace ms::ui {

class UiLayer {
public:
    // `glfwWindow` is null offscreen. Throws RuntimeError if the font is missing.
    UiLayer(void* glfwWindow, float scale, const std::string& fontFile);
    ~UiLayer();
    UiLayer(const UiLayer&) = delete;
    UiLayer& operator=(const UiLayer&) = delete;

    void newFrame(float dt, glm::ivec2 framebuffer);
    // Draws 3D labels projected by the gizmos, clipped to their viewport.
    void drawLabels(const std::vector<geometry::ScreenLabel>& labels);
    // Builds the draw data; when `draw` is false it is discarded (settling frames).
    void render(bool draw);
    float scale() const { return scale_; }

private:
    bool windowed_;
    float scale_;
    glm::vec2 framebufferScale_{1.0f};
};

}  // namespace ms::ui
