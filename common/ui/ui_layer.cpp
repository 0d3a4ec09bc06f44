#include "ui/ui_layer.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <imgui.h>
#include <imgui_internal.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>

#include "core/colour.hpp"
#include "core/errors.hpp"
#include "core/language.hpp"
#include "gl/gl.hpp"
#include "gl/state.hpp"
#include "ui/font_file.hpp"
#include "ui/imgui_gl3.hpp"
#include "ui/theme_style.hpp"
#include "ui/label_layout.hpp"
#include "ui/ui_scale.hpp"

namespace ms::ui {

namespace {
// Latin-1 and Œ œ for French (U+202F, the narrow no-break space, is general
// punctuation; tests/i18n checks every translated string against these), Greek for the course's α β γ,
// and the symbols its formulas use: ‖ • ′ (general punctuation), ₀-₉ ᵢ subscripts, ℝ, arrows,
// ∃ ∈ ≡ ≤ ≥ ≈ ∞ √ · (mathematical operators), ᵀ.
const ImWchar kGlyphRanges[] = {
    0x0020, 0x00FF,  // Basic Latin + Latin-1 (é è ê à ç ù î ô « » and U+00A0)
    0x0152, 0x0153,  // Œ œ (French)
    0x0370, 0x03FF,  // Greek
    0x1D00, 0x1D7F,  // phonetic extensions (ᵀ, ᵢ)
    0x2000, 0x206F,  // general punctuation
    0x2070, 0x209F,  // superscripts and subscripts
    0x2100, 0x214F,  // letterlike symbols (ℝ)
    0x2190, 0x21FF,  // arrows
    0x2200, 0x22FF,  // mathematical operators
    0x2300, 0x23FF,  // technical (⌈ ⌉ ⎡ ⎤)
    0x25A0, 0x25FF,  // geometric shapes (▶ ◀)
    0x2700, 0x27BF,  // dingbats (✓ ✗)
    0,
};
}  // namespace

static_assert(sizeof(ImWchar) == sizeof(unsigned short));
const unsigned short* glyphRanges() { return kGlyphRanges; }

UiLayer::UiLayer(void* window, float scale, const std::string& fontFile, bool captionFont)
    : windowed_(window != nullptr), keys_(static_cast<GLFWwindow*>(window)) {
    // Where the framebuffer is denser than the window (HiDPI on Wayland), ImGui's units are
    // window units: that part of the content scale is applied by the framebuffer, not the style.
    float density = 1.0f;
    if (window) {
        int w = 0, h = 0, fbw = 0, fbh = 0;
        glfwGetWindowSize(static_cast<GLFWwindow*>(window), &w, &h);
        glfwGetFramebufferSize(static_cast<GLFWwindow*>(window), &fbw, &fbh);
        if (w > 0 && fbw > w) density = float(fbw) / float(w);
    }
    density_ = density;
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini in the current folder: layout is ours, and reproducible
    io.LogFilename = nullptr;
    applyTheme(theme::get(theme::Id::Dark), 1.0f);  // until the app says which (setTheme)
    // Checked before stb_truetype reads it (ui/font_file.hpp), and the atlas is built
    // now, not at the first frame: a bad font is one error line at start-up, --no-ui too.
    font_ = readFontFile(fontFile);
    fontFile_ = fontFile;
    withCaptionFont_ = captionFont;
    buildForScale(scale);
    if (window) {
        if (!ImGui_ImplGlfw_InitForOpenGL(static_cast<GLFWwindow*>(window), true))
            throw RuntimeError("ImGui: cannot initialise the GLFW backend");
    }
    if (!MsImGui_ImplOpenGL3_Init("#version 330 core"))
        throw RuntimeError("ImGui: cannot initialise the OpenGL 3 renderer");
}

// The style's sizes and the fonts for `scale`: sizes from ImGui's defaults (ScaleAllSizes
// multiplies), the colours kept; the fonts rasterised at the new size, never scaled up.
void UiLayer::buildForScale(float scale) {
    scale_ = scale / density_;
    ImGuiStyle& style = ImGui::GetStyle();
    ImVec4 colours[ImGuiCol_COUNT];
    std::copy(std::begin(style.Colors), std::end(style.Colors), colours);
    style = ImGuiStyle();
    std::copy(std::begin(colours), std::end(colours), style.Colors);
    style.WindowRounding = 0.0f;
    style.FrameRounding = 3.0f;
    style.ScaleAllSizes(scale_);
    applyTheme(currentTheme(), std::max(1.0f, std::round(scale_)));  // its borders are sized with the scale
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    // The first font added is ImGui's default (the panel's); the caption font comes second.
    captionFont_ = nullptr;
    if (!compat::addFont(font_, kPanelFontPx * scale_, density_, kGlyphRanges) ||
        (withCaptionFont_ &&
         !(captionFont_ = compat::addFont(font_, kCaptionFontPx * scale_, density_, kGlyphRanges))) ||
        !io.Fonts->Build())
        throw RuntimeError(i18n::format(_("cannot build the UI font atlas from {1}"), {fontFile_}));
}

void UiLayer::setScale(float scale) {
    if (scale / density_ == scale_) return;
    buildForScale(scale);
    MsImGui_ImplOpenGL3_DestroyFontsTexture();
    if (!MsImGui_ImplOpenGL3_CreateFontsTexture()) throw RuntimeError("ImGui: cannot upload the UI font atlas");
    cached_.hashes.clear();  // the panel is drawn again, in the new size
}

UiLayer::~UiLayer() {
    if (cacheFbo_) glDeleteFramebuffers(1, &cacheFbo_);
    if (cacheColor_) glDeleteTextures(1, &cacheColor_);
    if (flipFbo_) glDeleteFramebuffers(1, &flipFbo_);
    if (flipColor_) glDeleteTextures(1, &flipColor_);
    bandLists_.clear();  // before the context their memory is counted in
    MsImGui_ImplOpenGL3_Shutdown();
    if (windowed_) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void UiLayer::setTheme(const theme::Theme& t) {
    applyTheme(t, std::max(1.0f, std::round(scale_)));
    cached_.hashes.clear();  // the panel's background is the theme's too, outside the hashed lists
}

void UiLayer::newFrame(float dt, glm::ivec2 fb) {
    MsImGui_ImplOpenGL3_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    if (windowed_) {
        ImGui_ImplGlfw_NewFrame();
    } else {
        io.DisplaySize = ImVec2(float(fb.x), float(fb.y));
        io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    }
    io.DeltaTime = dt > 0.0f ? dt : 1.0f / 60.0f;
    framebufferScale_ = {io.DisplayFramebufferScale.x, io.DisplayFramebufferScale.y};
    ImGui::NewFrame();
}

// The demo's overlay on the background list, shape by shape as queued (gl/overlay.hpp): a text's
// size is ImGui's CalcTextSize (rounded up across), its box 3 px beside and 1 px above and below
// it (times its size), as the screen labels' boxes.
void UiLayer::drawOverlay(const gl::Overlay& overlay) {
    if (overlay.empty()) return;
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const glm::vec2 density = framebufferScale_;
    auto toUi = [&](glm::vec2 px) { return ImVec2(px.x / density.x, px.y / density.y); };
    for (const gl::OverlayShape& shape : overlay.shapes()) {
        if (const auto* t = std::get_if<gl::OverlayText>(&shape)) {
            const float fontSize = ImGui::GetFontSize() * t->size;
            const float wrap = gl::wrapWidth(*t, density);
            ImVec2 size = ImGui::GetFont()->CalcTextSizeA(fontSize, FLT_MAX, wrap, t->text.c_str());
            size.x = float(int(size.x + 0.99999f));  // as ImGui::CalcTextSize rounds it
            const glm::vec2 at = gl::placeText(*t, glm::vec2(size.x, size.y), fontSize, density);
            if (t->box.a > 0.0f)
                draw->AddRectFilled(ImVec2(at.x - 3.0f * t->size, at.y - 1.0f),
                                    ImVec2(at.x + size.x + 3.0f * t->size, at.y + size.y + 1.0f),
                                    imColour32(glm::vec3(t->box), t->box.a), 3.0f * t->size);
            draw->AddText(ImGui::GetFont(), fontSize, ImVec2(at.x, at.y), imColour32(glm::vec3(t->color), t->color.a),
                          t->text.c_str(), nullptr, wrap);
        } else if (const auto* l = std::get_if<gl::OverlayLine>(&shape)) {
            draw->AddLine(toUi(l->from), toUi(l->to), imColour32(glm::vec3(l->color), l->color.a), l->width);
        } else if (const auto* c = std::get_if<gl::OverlayCircle>(&shape)) {
            draw->AddCircle(toUi(c->at), c->radius, imColour32(glm::vec3(c->color), c->color.a), c->segments, c->width);
        }
    }
}

void UiLayer::drawLabels(const std::vector<gl::ScreenLabel>& labels) {
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const glm::vec2 s = 1.0f / framebufferScale_;
    const theme::Theme& theme = currentTheme();
    // The box over the scene's background, as the blend will draw it: a label's colour is kept
    // at 4.5:1 (WCAG AA for text) against it, whatever colour the demo chose it for.
    const glm::vec3 box = colour::over(theme.labelBox, theme.sceneBg);
    // The box drawn is the text and its background margin (3 px each side, 1 px above and below,
    // times the label's size): boxes that do not overlap have legible text.
    std::vector<LabelBox> boxes;
    boxes.reserve(labels.size());
    for (const auto& l : labels) {
        const glm::vec2 margin(3.0f * l.size, 1.0f);
        const ImVec2 text =
            ImGui::GetFont()->CalcTextSizeA(ImGui::GetFontSize() * l.size, FLT_MAX, 0.0f, l.text.c_str());
        boxes.push_back({l.pos * s, glm::vec2(text.x, text.y) + 2.0f * margin,
                         glm::vec4(l.clip.x * s.x, l.clip.y * s.y, l.clip.z * s.x, l.clip.w * s.y), l.priority});
    }
    const std::vector<glm::vec2> corners = placeLabels(boxes);
    for (size_t i = 0; i < labels.size(); ++i) {
        const auto& l = labels[i];
        const glm::vec2 margin(3.0f * l.size, 1.0f);
        const glm::vec4& c = boxes[i].clip;
        draw->PushClipRect(ImVec2(c.x, c.y), ImVec2(c.x + c.z, c.y + c.w), true);
        const glm::vec2 a = corners[i], b = corners[i] + boxes[i].size;
        draw->AddRectFilled(ImVec2(a.x, a.y), ImVec2(b.x, b.y), imColour32(glm::vec3(theme.labelBox), theme.labelBox.a),
                            3.0f * l.size);
        draw->AddText(ImGui::GetFont(), ImGui::GetFontSize() * l.size, ImVec2(a.x + margin.x, a.y + margin.y),
                      imColour32(colour::withContrast(glm::vec3(l.color), box, 4.5), l.color.a), l.text.c_str());
        draw->PopClipRect();
    }
}

namespace {

// The panel's cache is kept in bands of rows; a band's pixels are a function of the triangles
// that may touch it, in the order they are drawn (with their command's clip rectangle and
// texture), so one hash per band over those says which bands to draw again.
constexpr int kBandPx = 16;
constexpr std::uint64_t kFnvBasis = 1469598103934665603ull, kFnvPrime = 1099511628211ull;

// FNV-1a, eight bytes a step, the last step's word padded with zeros (a vertex is 20 bytes: three
// steps, where a byte a step for its colour made it six).
std::uint64_t mix(std::uint64_t h, const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    std::uint64_t word;
    for (; n >= 8; p += 8, n -= 8) {
        std::memcpy(&word, p, 8);
        h = (h ^ word) * kFnvPrime;
    }
    if (n > 0) {
        word = 0;
        std::memcpy(&word, p, n);
        h = (h ^ word) * kFnvPrime;
    }
    return h;
}

// The pixels (framebuffer pixels, top down) a triangle may touch: its extent and a pixel more on
// each side, whatever the rasterizer's rounding: columns x to z, rows y to w, inclusive.
glm::ivec4 triangleBox(const ImDrawVert& a, const ImDrawVert& b, const ImDrawVert& c, ImVec2 scale) {
    const float left = std::min({a.pos.x, b.pos.x, c.pos.x}) * scale.x,
                right = std::max({a.pos.x, b.pos.x, c.pos.x}) * scale.x,
                top = std::min({a.pos.y, b.pos.y, c.pos.y}) * scale.y,
                bottom = std::max({a.pos.y, b.pos.y, c.pos.y}) * scale.y;
    return {int(std::floor(left)) - 1, int(std::floor(top)) - 1, int(std::ceil(right)) + 1, int(std::ceil(bottom)) + 1};
}

// Calls `f(the three vertices of one triangle)` for each triangle of `lists`, and `cmd(command)`
// before each command's. False where a command is a callback (not triangles).
template <class Cmd, class Tri>
bool forEachTriangle(const std::vector<ImDrawList*>& lists, Cmd cmd, Tri f) {
    for (const ImDrawList* l : lists)
        for (const ImDrawCmd& c : l->CmdBuffer) {
            if (c.UserCallback) return false;
            cmd(c);
            const ImDrawIdx* idx = l->IdxBuffer.Data + c.IdxOffset;
            const ImDrawVert* vtx = l->VtxBuffer.Data + c.VtxOffset;
            for (unsigned t = 0; t + 2 < c.ElemCount; t += 3) {
                const ImDrawVert &a = vtx[idx[t]], &b = vtx[idx[t + 1]], &v = vtx[idx[t + 2]];
                f(a, b, v);
            }
        }
    return true;
}

// The frame's triangles of each group of lists, one group after the other, into `out`: each with
// its hash and box, the ones that may touch each band of kBandPx rows, and one hash per band over
// those, in order; `out.starts`: each group's first triangle. No band hashes where a list holds a
// callback (drawn whole, never cached in part).
void collectTriangles(std::initializer_list<const std::vector<ImDrawList*>*> groups, glm::ivec2 sizePx, ImVec2 scale,
                      PanelTriangles& out) {
    const size_t bands = size_t((sizePx.y + kBandPx - 1) / kBandPx);
    out.triangles.clear();
    out.starts.clear();
    out.bands.resize(bands);
    for (auto& band : out.bands) band.clear();
    out.hashes.assign(bands, mix(kFnvBasis, &sizePx, sizeof sizePx));
    std::uint64_t command = 0;
    auto add = [&](const ImDrawVert& a, const ImDrawVert& b, const ImDrawVert& v) {
        const glm::ivec4 box = triangleBox(a, b, v, scale);
        const std::uint64_t t = mix(mix(mix(command, &a, sizeof a), &b, sizeof b), &v, sizeof v);
        const auto index = unsigned(out.triangles.size());
        out.triangles.push_back({t, box});
        const int first = std::max(0, box.y / kBandPx), last = std::min(int(bands) - 1, box.w / kBandPx);
        for (int i = first; i <= last; ++i) {
            out.hashes[size_t(i)] = (out.hashes[size_t(i)] ^ t) * kFnvPrime;
            out.bands[size_t(i)].push_back(index);
        }
    };
    auto newCommand = [&](const ImDrawCmd& c) {
        command = mix(mix(kFnvBasis, &c.ClipRect, sizeof c.ClipRect), &c.TextureId, sizeof c.TextureId);
    };
    bool ok = true;
    for (const std::vector<ImDrawList*>* lists : groups) {
        out.starts.push_back(out.triangles.size());
        ok = ok && forEachTriangle(*lists, newCommand, add);
    }
    if (!ok) out.hashes.clear();
}

// Renders some of the frame's draw lists (ImGui's renderer takes a whole ImDrawData).
// `scissorLimit` (x, y, width, height, bottom up): no pixel outside it is drawn.
void renderLists(const ImDrawData* all, const std::vector<ImDrawList*>& lists, ImVec2 displaySize,
                 const int* scissorLimit = nullptr) {
    if (lists.empty()) return;
    ImDrawData d = *all;
    compat::setDrawLists(d, lists);
    d.DisplaySize = displaySize;
    MsImGui_ImplOpenGL3_SetScissorLimit(scissorLimit);
    MsImGui_ImplOpenGL3_RenderDrawData(&d);
    MsImGui_ImplOpenGL3_SetScissorLimit(nullptr);
}

// Whether any triangle of `lists` may draw left of `columnWidth` (ImGui's units): one vertex
// there, inside its command's clip rectangle, is enough. A callback may draw anywhere.
bool reachesColumn(const std::vector<ImDrawList*>& lists, float columnWidth) {
    for (const ImDrawList* l : lists)
        for (const ImDrawCmd& c : l->CmdBuffer) {
            if (c.UserCallback) return true;
            if (c.ClipRect.x >= columnWidth || c.ClipRect.z <= c.ClipRect.x || c.ClipRect.w <= c.ClipRect.y) continue;
            for (unsigned i = 0; i < c.ElemCount; ++i)
                if (l->VtxBuffer[int(c.VtxOffset + l->IdxBuffer[int(c.IdxOffset + i)])].pos.x < columnWidth)
                    return true;
        }
    return false;
}

// The panel column's own pixels: its background, then (after the panel is drawn, in a cache) its
// right edge line in its last column. Clears, scissored, not ImGui rectangles: on a software
// renderer a textured, blended quad the panel's size costs milliseconds.
void clearTo(ImGuiCol colour, const glm::ivec4& rect) {
    const ImVec4 c = ImGui::GetStyle().Colors[colour];
    glClearColor(c.x, c.y, c.z, 1.0f);
    gl::clearViewport(rect, GL_COLOR_BUFFER_BIT);
}
void clearPanelBackground(int widthPx, int heightPx) { clearTo(ImGuiCol_WindowBg, {0, 0, widthPx, heightPx}); }
void clearPanelEdge(int widthPx, int heightPx) { clearTo(ImGuiCol_Border, {widthPx - 1, 0, 1, heightPx}); }

// A framebuffer object `fbo` (made when 0) drawing into `texture` (made when 0), given new
// storage of `size` (one level, nearest, no data; the 2D texture binding left as it was). It
// stays bound to GL_FRAMEBUFFER.
void newTarget(unsigned& fbo, unsigned& texture, glm::ivec2 size, GLint internalFormat, GLenum format) {
    if (!fbo) glGenFramebuffers(1, &fbo);
    if (!texture) glGenTextures(1, &texture);
    GLint bound = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, internalFormat, size.x, size.y, 0, format, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, GLuint(bound));
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
}

// A band of the cache's texture cleared to the panel's background. Where GL has glClearTexSubImage
// (4.4, or ARB_clear_texture), that: llvmpipe fills the memory, where it draws a scissored glClear
// as a quad (1.9 M instructions a frame for rotations' four bands at 1080p); else a scissored clear.
void clearBand(unsigned texture, const glm::ivec4& rect) {
    static const bool clearTexture = glClearTexSubImage && gl::hasVersionOrExtension(4, 4, "GL_ARB_clear_texture");
    if (!clearTexture) return clearTo(ImGuiCol_WindowBg, rect);
    const ImVec4 c = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    const float rgba[4] = {c.x, c.y, c.z, 1.0f};
    glClearTexSubImage(texture, 0, rect.x, rect.y, 0, rect.z, rect.w, 1, GL_RGBA, GL_FLOAT, rgba);
}

}  // namespace

// The whole panel column comes from the cache in one copy: background, edge line and the lists
// of the column's windows (the panel, the status strip below it). A scissored clear of the column
// every frame cost more than the copy (llvmpipe draws it as a quad). While the panel changes (an
// animation's numbers, an orbit's camera), only the parts whose triangles changed are drawn again
// into the cache: for each run of bands of rows whose hash changed, the columns those bands'
// changed triangles may touch (old and new: those not in the longest run of triangles both
// frames hold in the same order, ui/panel_cache.hpp); the rectangle is cleared, then drawn with
// every triangle that may touch it, the renderer's scissor cut to it. The same pixels as drawing
// the whole column, for a fraction of the rasterizer's work (a number that changes is a few glyphs
// in one or two bands).
// Into a window, the column goes through a second copy of the cache, upside down (copyToWindow).
// Each list is drawn with the projection it had when it was drawn straight into the frame (the
// goldens' pixels): the panel's in the column's width, the other windows' in the frame's.
void UiLayer::drawPanelCached(ImDrawData* all, const std::vector<ImDrawList*>& panel,
                              const std::vector<ImDrawList*>& others, int widthPx, bool partial) {
    const glm::ivec2 size(widthPx, int(all->DisplaySize.y * all->FramebufferScale.y));
    GLint target = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    collectTriangles({&panel, &others}, size, all->FramebufferScale, current_);
    if (size != cacheSize_) {
        newTarget(cacheFbo_, cacheColor_, size, GL_RGBA8, GL_RGBA);
        cacheSize_ = size;
        cached_.hashes.clear();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, cacheFbo_);
    const ImVec2 columnSize(float(size.x) / all->FramebufferScale.x, all->DisplaySize.y);
    // Both groups in the rectangle `limit` (all when null); they do not overlap (disjoint windows).
    auto draw = [&](const int* limit, glm::ivec4 area) {
        const PanelTriangles::Triangle* boxes = current_.triangles.data();  // the panel's, then the others'
        renderLists(all, limit ? trianglesIn(panel, area, boxes) : panel, columnSize, limit);
        renderLists(all, limit ? trianglesIn(others, area, boxes + current_.starts[1]) : others, all->DisplaySize,
                    limit);
    };
    const std::vector<std::uint64_t>&bands = current_.hashes, &was = cached_.hashes;
    std::vector<glm::ivec4> redrawn;  // the rectangles drawn again (x, y, width, height; rows bottom up)
    if (bands.empty() || was.size() != bands.size()) {  // nothing cached (or a callback): the whole column
        redrawn.push_back({0, 0, size.x, size.y});
        clearPanelBackground(size.x, size.y);
        draw(nullptr, {});
        clearPanelEdge(size.x, size.y);  // over the panel window's own border
    } else {
        for (size_t b0 = 0; b0 < bands.size();) {
            if (bands[b0] == was[b0]) {
                ++b0;
                continue;
            }
            size_t b1 = b0;  // one run of changed bands: rows [top, bottom), columns [left, right)
            int left = size.x, right = 0;
            for (; b1 < bands.size() && bands[b1] != was[b1]; ++b1) {
                const glm::ivec2 columns = changedColumns(cached_, current_, b1, size.x);
                left = std::min(left, columns.x);
                right = std::max(right, columns.y);
            }
            const int top = int(b0) * kBandPx, bottom = std::min(size.y, int(b1) * kBandPx);
            b0 = b1;
            if (left >= right) continue;  // nothing changed within the column
            const glm::ivec4 rect(left, size.y - bottom, right - left, bottom - top);  // bottom up, as GL counts rows
            clearBand(cacheColor_, rect);
            draw(&rect.x, {left, top, right, bottom});
            if (right == size.x) clearTo(ImGuiCol_Border, {size.x - 1, rect.y, 1, rect.w});
            redrawn.push_back(rect);
        }
    }
    std::swap(cached_, current_);
    glDisable(GL_SCISSOR_TEST);  // a blit is cut to the scissor box too
    if (target == 0) {
        copyToWindow(size, std::move(redrawn), partial);
    } else {
        columnAlone_ = false;  // a framebuffer object's column: nothing for App::present
        glBindFramebuffer(GL_READ_FRAMEBUFFER, cacheFbo_);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(target));
        glBlitFramebuffer(0, 0, size.x, size.y, 0, 0, size.x, size.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        flipStale_ = true;  // the parts redrawn now are not in the upside-down copy
    }
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target));
}

// The cache's column into the window's back buffer, through a copy of the cache kept upside down
// in the window's own pixel format (BGRA): with both, Mesa's software renderer (llvmpipe), whose
// window rows run top down in memory, copies the column as memory, where a copy from the cache
// itself is a textured quad through its fragment pipeline (21 M instructions a frame at 1080p,
// docs/speed.md). Only the rectangles redrawn this frame are copied into the upside-down copy, and
// with `partial` (the screen still shows the rest: App::present) only those into the window too.
// The pixels are the cache's, byte for byte, on any driver: two nearest copies, flipped twice.
void UiLayer::copyToWindow(glm::ivec2 size, std::vector<glm::ivec4> rects, bool partial) {
    if (size != flipSize_) {
        // An unsized GL_RGBA given as GL_BGRA bytes: Mesa stores it as BGRA, the window's format.
        newTarget(flipFbo_, flipColor_, size, GL_RGBA, GL_BGRA);
        flipSize_ = size;
        flipStale_ = true;
    }
    if (flipStale_) {
        rects.assign(1, {0, 0, size.x, size.y});
        partial = false;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, cacheFbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, flipFbo_);
    for (const glm::ivec4 r : rects)  // rows [y, y + h) of the cache are rows [H - y - h, H - y) here
        glBlitFramebuffer(r.x, r.y, r.x + r.z, r.y + r.w, r.x, size.y - r.y, r.x + r.z, size.y - r.y - r.w,
                          GL_COLOR_BUFFER_BIT, GL_NEAREST);
    flipStale_ = false;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, flipFbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    if (partial) {
        for (const glm::ivec4 r : rects)  // and back: rows [H - y - h, H - y) here are rows [y, y + h) there
            glBlitFramebuffer(r.x, size.y - r.y, r.x + r.z, size.y - r.y - r.w, r.x, r.y, r.x + r.z, r.y + r.w,
                              GL_COLOR_BUFFER_BIT, GL_NEAREST);
        columnRects_ = std::move(rects);
    } else {
        glBlitFramebuffer(0, size.y, size.x, 0, 0, 0, size.x, size.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    partialColumn_ = windowColumnIncomplete_ = partial;
}

void UiLayer::completeWindowColumn() {
    if (!windowColumnIncomplete_) return;
    GLint read = 0, draw = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
    const bool scissor = glIsEnabled(GL_SCISSOR_TEST);
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, flipFbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, flipSize_.y, flipSize_.x, 0, 0, 0, flipSize_.x, flipSize_.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw));
    if (scissor) glEnable(GL_SCISSOR_TEST);
    windowColumnIncomplete_ = false;
}

// The triangles of `lists` that may touch `area` (columns [x, z), rows [y, w), top down), in their
// order, copied into lists of our own (vertices copied three a triangle; a new list before the
// index type overflows). `boxes`: the triangles' boxes, in the same order (collectTriangles).
std::vector<ImDrawList*> UiLayer::trianglesIn(const std::vector<ImDrawList*>& lists, glm::ivec4 area,
                                              const PanelTriangles::Triangle* boxes) {
    size_t used = 0;
    ImDrawList* out = nullptr;
    const ImDrawCmd* source = nullptr;  // the command `out`'s last command copies
    auto next = [&] {
        if (used == bandLists_.size())
            bandLists_.push_back(std::make_unique<ImDrawList>(ImGui::GetDrawListSharedData()));
        out = bandLists_[used++].get();
        out->CmdBuffer.resize(0);
        out->IdxBuffer.resize(0);
        out->VtxBuffer.resize(0);
        source = nullptr;
    };
    const ImDrawCmd* current = nullptr;
    forEachTriangle(
        lists, [&](const ImDrawCmd& c) { current = &c; },
        [&](const ImDrawVert& a, const ImDrawVert& b, const ImDrawVert& v) {
            const glm::ivec4 box = (boxes++)->box;
            if (box.w < area.y || box.y >= area.w || box.z < area.x || box.x >= area.z) return;
            if (!out || out->VtxBuffer.Size + 3 > int(std::numeric_limits<ImDrawIdx>::max())) next();
            if (source != current) {
                ImDrawCmd c = *current;
                c.VtxOffset = 0;
                c.IdxOffset = unsigned(out->IdxBuffer.Size);
                c.ElemCount = 0;
                out->CmdBuffer.push_back(c);
                source = current;
            }
            for (const ImDrawVert* p : {&a, &b, &v}) {
                out->IdxBuffer.push_back(ImDrawIdx(out->VtxBuffer.Size));
                out->VtxBuffer.push_back(*p);
            }
            out->CmdBuffer.back().ElemCount += 3;
        });
    std::vector<ImDrawList*> result;
    for (size_t i = 0; i < used; ++i) result.push_back(bandLists_[i].get());
    return result;
}

void UiLayer::render(bool draw, std::initializer_list<const char*> column, int panelWidthPx) {
    ImGui::Render();
    // A new frame in the back buffer (cleared): nothing of the last one's column to complete.
    partialColumn_ = windowColumnIncomplete_ = columnAlone_ = false;
    if (!draw) return;
    ImDrawData* all = ImGui::GetDrawData();
    const bool hasColumn = column.size() > 0 && panelWidthPx > 0;
    ImGuiWindow* panel = hasColumn ? ImGui::FindWindowByName(*column.begin()) : nullptr;
    if (!panel || !panel->WasActive) {
        if (hasColumn) {
            const int heightPx = int(all->DisplaySize.y * all->FramebufferScale.y);
            clearPanelBackground(panelWidthPx, heightPx);
            clearPanelEdge(panelWidthPx, heightPx);
        }
        MsImGui_ImplOpenGL3_RenderDrawData(all);
        return;
    }
    std::vector<ImGuiWindow*> roots{panel};  // the column's windows that were drawn, the panel first
    for (auto name = column.begin() + 1; name != column.end(); ++name)
        if (ImGuiWindow* w = ImGui::FindWindowByName(*name); w && w->WasActive) roots.push_back(w);
    // The column's lists (its windows and their child windows) are drawn first, into and from the
    // cache; the lists before them in the draw data (the background list: the overlay, the labels)
    // and after them (other windows, popups, tooltips, the foreground list) over it, in their order.
    std::vector<ImDrawList*> before, inPanel, inOthers, after;
    for (int i = 0; i < all->CmdListsCount; ++i) {
        ImDrawList* l = all->CmdLists[i];
        ImGuiWindow* root = nullptr;
        for (ImGuiWindow* w : GImGui->Windows)
            if (w->DrawList == l && std::find(roots.begin(), roots.end(), w->RootWindow) != roots.end())
                root = w->RootWindow;
        if (root)
            (root == panel ? inPanel : inOthers).push_back(l);
        else
            (inPanel.empty() && inOthers.empty() ? before : after).push_back(l);
    }
    // Drawn over the column, a list needs the whole column under it in the back buffer (a question
    // only where parts can be shown: it reads every vertex of those lists).
    const float columnWidth = float(panelWidthPx) / all->FramebufferScale.x;
    columnAlone_ = partialPossible_ && !reachesColumn(before, columnWidth) && !reachesColumn(after, columnWidth);
    drawPanelCached(all, inPanel, inOthers, panelWidthPx, partialAllowed_ && columnAlone_);
    renderLists(all, before, all->DisplaySize);
    renderLists(all, after, all->DisplaySize);
}

}  // namespace ms::ui
