// Dear ImGui glue: context, the UI font (Latin-1, Greek and the mathematical
// symbols the course uses), the GLFW platform backend in a window, a headless
// frame source offscreen, and the renderer on mathsynth's GL loader.
#pragma once

#include <glm/glm.hpp>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "core/theme.hpp"
#include "gl/gizmos.hpp"
#include "ui/imgui_compat.hpp"
#include "ui/panel_cache.hpp"

struct ImDrawData;
struct ImDrawList;
struct ImFont;

namespace ms::ui {

// The code points the UI font is loaded with: [first, last] pairs, 0-terminated
// (ImGui draws '?' for anything else; tests/i18n checks every string against it).
const unsigned short* glyphRanges();

class UiLayer {
public:
    // `glfwWindow` is null offscreen. Throws RuntimeError if the font is missing.
    // `captionFont`: also load the font large, for lecture captions (a window, or --lecture);
    // left out of the goldens' runs so that their atlas stays as it was.
    UiLayer(void* glfwWindow, float scale, const std::string& fontFile, bool captionFont = false);
    ~UiLayer();
    UiLayer(const UiLayer&) = delete;
    UiLayer& operator=(const UiLayer&) = delete;

    // ImGui's colours, the panel's and the labels' from the theme (ui/theme_style.hpp).
    void setTheme(const theme::Theme& t);
    void newFrame(float dt, glm::ivec2 framebuffer);
    // Draws a demo's overlay (gl/overlay.hpp) over the scene, in its order; before drawLabels.
    void drawOverlay(const gl::Overlay& overlay);
    // Draws 3D labels projected by the gizmos, clipped to their viewport.
    void drawLabels(const std::vector<gl::ScreenLabel>& labels);
    // Builds the draw data; when `draw` is false it is discarded (settling frames).
    // The column `panelWidthPx` wide on the left holds the windows named in `column` (the panel
    // first, then any other, such as a status strip below it; each with its child windows): it is
    // drawn from a cache whose parts are redrawn only where their contents change; the whole
    // column, its background and right edge line included, is the UI's to draw.
    void render(bool draw, std::initializer_list<const char*> column = {}, int panelWidthPx = 0);
    // Into a window whose context can show parts of a frame (`possible`: App::present), and whose
    // screen still shows the last frame's column (`screenShowsColumn`): whether the next render()
    // may copy into the back buffer only the parts of the column that changed. Where it is not
    // possible, render() does not look at whether anything reaches into the column.
    void allowPartialColumn(bool possible, bool screenShowsColumn) {
        partialPossible_ = possible;
        partialAllowed_ = possible && screenShowsColumn;
    }
    // After render(): the rectangles of the column it copied into the window's back buffer, where
    // it copied only those (x, y, width, height, rows bottom up; none when nothing changed), or
    // null where it copied the whole column or none.
    const std::vector<glm::ivec4>* partialColumn() const { return partialColumn_ ? &columnRects_ : nullptr; }
    // After render(): whether the window's column is the cache's alone this frame, with no other
    // window, popup, label or overlay reaching into it (false where parts are not possible).
    bool columnFromCacheAlone() const { return columnAlone_; }
    // The whole column into the window's back buffer again where render() copied only its changed
    // parts: before the back buffer is read (a screenshot) or swapped whole.
    void completeWindowColumn();
    // The UI's scale in ImGui's units (the content scale that the framebuffer does not already apply).
    float scale() const { return scale_; }
    // Ctrl+= / Ctrl+-, full screen, lecture mode: the style and the fonts built again for `scale`
    // (in pixels per pixel at scale 1, as the constructor takes it). Call between frames.
    void setScale(float scale);
    // The large font for lecture captions (kCaptionFontPx at scale 1), or null when not loaded.
    ImFont* captionFont() const { return captionFont_; }
    static constexpr float kCaptionFontPx = 34.0f;
    // The app's shortcut keys (GLFW codes) pressed since the last frame, in order; call after newFrame.
    std::vector<compat::Shortcut> takeShortcutKeys(std::initializer_list<int> keys) { return keys_.take(keys); }

private:
    void buildForScale(float scale);
    void drawPanelCached(ImDrawData* all, const std::vector<ImDrawList*>& panel, const std::vector<ImDrawList*>& others,
                         int widthPx, bool partial);
    void copyToWindow(glm::ivec2 size, std::vector<glm::ivec4> rects, bool partial);
    std::vector<ImDrawList*> trianglesIn(const std::vector<ImDrawList*>& lists, glm::ivec4 area,
                                         const PanelTriangles::Triangle* boxes);

    bool windowed_;
    compat::ShortcutKeys keys_;  // before ImGui's GLFW backend, which chains to its key callback
    // The panel cache: an offscreen copy of the panel column, redrawn in parts where its triangles
    // change. `cached_` is what it was drawn with (no band hashes: nothing cached), `current_` the
    // frame's, compared with it (their storage reused frame to frame).
    unsigned cacheFbo_ = 0, cacheColor_ = 0;  // a framebuffer object and its GL_RGBA8 texture
    glm::ivec2 cacheSize_{0};
    PanelTriangles cached_, current_;
    // The cache upside down in the window's pixel format, for a window (copyToWindow); stale when
    // the cache was redrawn for a framebuffer object (an offscreen frame) without it.
    unsigned flipFbo_ = 0, flipColor_ = 0;
    glm::ivec2 flipSize_{0};
    bool flipStale_ = true;
    // The column in a window's back buffer copied in parts (allowPartialColumn): possible on this
    // context; allowed for this frame; this frame's parts; whether the back buffer lacks the rest
    // (completeWindowColumn); whether nothing but the cache is in the column this frame.
    bool partialPossible_ = false, partialAllowed_ = false, partialColumn_ = false, windowColumnIncomplete_ = false,
         columnAlone_ = false;
    std::vector<glm::ivec4> columnRects_;
    std::vector<std::unique_ptr<ImDrawList>> bandLists_;  // the triangles of a band redrawn, reused frame to frame
    float scale_ = 1.0f;
    float density_ = 1.0f;  // framebuffer pixels per ImGui unit (HiDPI Wayland)
    std::vector<unsigned char> font_;  // the checked font file's bytes, for each rebuild
    std::string fontFile_;
    bool withCaptionFont_ = false;
    ImFont* captionFont_ = nullptr;
    glm::vec2 framebufferScale_{1.0f};
};

}  // namespace ms::ui
