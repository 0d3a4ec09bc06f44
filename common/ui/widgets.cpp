#include "ui/widgets.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <imgui.h>
#include <vector>

#include "core/language.hpp"
#include "ui/theme_style.hpp"

namespace ms::ui {

namespace {
// ImGui wraps after any ',' as after a word: in French the decimal comma would split 0,|25 across
// two lines. French text therefore wraps at spaces only (U+202F and U+00A0 never break); English
// keeps ImGui's own wrapping, pixel for pixel.
std::string breakAtSpaces(const std::string& text, float width);
void wrapped(const std::string& text) {
    if (!i18n::french()) {
        ImGui::TextWrapped("%s", text.c_str());
        return;
    }
    const std::string lines = breakAtSpaces(text, std::max(1.0f, ImGui::GetContentRegionAvail().x));
    ImGui::TextUnformatted(lines.c_str(), lines.c_str() + lines.size());
}
std::string breakAtSpaces(const std::string& text, float width) {
    std::string lines;  // the text with its breaks, drawn at once: the same line spacing as TextWrapped
    size_t start = 0;
    do {
        const size_t newline = std::min(text.find('\n', start), text.size());
        size_t end = newline;  // the longest run of whole words up to `newline` that fits
        while (end > start && ImGui::CalcTextSize(text.data() + start, text.data() + end).x > width) {
            const size_t space = text.rfind(' ', end - 1);
            if (space == std::string::npos || space <= start) {
                end = std::min(text.find(' ', start + 1), newline);  // one word wider than the panel
                break;
            }
            end = space;
        }
        if (start > 0) lines += '\n';
        lines.append(text, start, end - start);
        start = end;
        while (start < newline && text[start] == ' ') ++start;
        if (start == newline) ++start;
    } while (start < text.size());
    return lines;
}
}  // namespace

float wrappedHeight(const std::string& text, float width) {
    if (!i18n::french()) return ImGui::CalcTextSize(text.c_str(), nullptr, false, std::max(1.0f, width)).y;
    return ImGui::CalcTextSize(breakAtSpaces(text, std::max(1.0f, width)).c_str()).y;
}

void muted(const std::string& text) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    wrapped(text);
    ImGui::PopStyleColor();
}

std::string fieldLabel(const std::string& label, const std::string& id) {
    const float room = ImGui::GetContentRegionAvail().x - ImGui::CalcItemWidth() - ImGui::GetStyle().ItemInnerSpacing.x;
    if (ImGui::CalcTextSize(label.c_str()).x <= room) return label + "##" + id;
    wrapped(label);
    ImGui::SetNextItemWidth(-FLT_MIN);
    return "##" + id;
}

bool checkbox(const std::string& label, const std::string& id, bool* v) {
    const float room =
        ImGui::GetContentRegionAvail().x - ImGui::GetFrameHeight() - ImGui::GetStyle().ItemInnerSpacing.x;
    if (ImGui::CalcTextSize(label.c_str()).x <= room) return ImGui::Checkbox((label + "##" + id).c_str(), v);
    const bool changed = ImGui::Checkbox(("##" + id).c_str(), v);
    ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
    wrapped(label);
    return changed;
}

void sameLineIfFits(float width) {
    ImGui::SameLine();
    if (ImGui::GetContentRegionAvail().x < width) ImGui::NewLine();
}

float buttonWidth(const char* label) {
    return ImGui::CalcTextSize(label, nullptr, true).x + 2.0f * ImGui::GetStyle().FramePadding.x;
}

void heading(const char* text) {
    ImGui::Spacing();
    ImGui::PushStyleColor(ImGuiCol_Text, imColour(currentTheme().heading));
    wrapped(text);
    ImGui::PopStyleColor();
    ImGui::Separator();
}

void formula(const std::string& text) { wrapped(text); }

void note(const std::string& text) {
    ImGui::PushStyleColor(ImGuiCol_Text, imColour(currentTheme().textSecondary));
    wrapped(text);
    ImGui::PopStyleColor();
}

void warning(const std::string& text) {
    ImGui::PushStyleColor(ImGuiCol_Text, imColour(currentTheme().warning));
    wrapped(text);
    ImGui::PopStyleColor();
}

void vector(const char* name, const glm::vec4& v, int d) { formula(std::string(name) + " = " + tuple(v, d)); }

void vector(const char* name, const glm::vec3& v, int d) { formula(std::string(name) + " = " + tuple(v, d)); }

namespace {

// Draws rows of cell strings between square brackets, columns right-aligned.
void bracketed(const char* name, const std::vector<std::string>& cells, int rows, int cols, unsigned highlight) {
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImGuiStyle& style = ImGui::GetStyle();
    std::vector<float> colWidth(size_t(cols), 0.0f);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
            colWidth[size_t(c)] =
                std::max(colWidth[size_t(c)], ImGui::CalcTextSize(cells[size_t(r * cols + c)].c_str()).x);
    const float gap = ImGui::CalcTextSize("  ").x;
    const float lineH = ImGui::GetTextLineHeight();
    float nameW = name && *name ? ImGui::CalcTextSize(name).x + ImGui::CalcTextSize(" = ").x : 0.0f;
    float width = 0.0f;
    for (float w : colWidth) width += w + gap;
    const float bracketW = lineH * 0.35f;
    // A name and matrix wider than the panel (a long name, a high UI scale): "name =" on its own
    // line, the matrix below it.
    if (nameW > 0.0f && nameW + 2.0f * bracketW + gap * 0.5f + width + 2.0f > ImGui::GetContentRegionAvail().x) {
        ImGui::TextUnformatted((std::string(name) + " =").c_str());
        nameW = 0.0f;
    }
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float height = rows * lineH + (rows - 1) * style.ItemSpacing.y * 0.5f;
    const float rowStep = lineH + style.ItemSpacing.y * 0.5f;
    const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
    if (nameW > 0.0f) {
        const std::string label = std::string(name) + " = ";
        draw->AddText(ImVec2(origin.x, origin.y + height * 0.5f - lineH * 0.5f), text, label.c_str());
    }
    const float left = origin.x + nameW;
    const float right = left + bracketW + gap * 0.5f + width + bracketW;
    const float thick = std::max(1.0f, lineH / 14.0f);
    draw->AddLine(ImVec2(left, origin.y), ImVec2(left, origin.y + height), text, thick);
    draw->AddLine(ImVec2(left, origin.y), ImVec2(left + bracketW, origin.y), text, thick);
    draw->AddLine(ImVec2(left, origin.y + height), ImVec2(left + bracketW, origin.y + height), text, thick);
    draw->AddLine(ImVec2(right, origin.y), ImVec2(right, origin.y + height), text, thick);
    draw->AddLine(ImVec2(right, origin.y), ImVec2(right - bracketW, origin.y), text, thick);
    draw->AddLine(ImVec2(right, origin.y + height), ImVec2(right - bracketW, origin.y + height), text, thick);
    for (int r = 0; r < rows; ++r) {
        float x = left + bracketW + gap * 0.5f;
        for (int c = 0; c < cols; ++c) {
            const std::string& s = cells[size_t(r * cols + c)];
            const float w = ImGui::CalcTextSize(s.c_str()).x;
            const ImVec2 p(x + colWidth[size_t(c)] - w, origin.y + r * rowStep);
            if (highlight & (1u << (r * cols + c)))
                draw->AddRectFilled(ImVec2(x - gap * 0.25f, p.y),
                                    ImVec2(x + colWidth[size_t(c)] + gap * 0.25f, p.y + lineH),
                                    IM_COL32(200, 140, 30, 120), 2.0f);
            draw->AddText(p, text, s.c_str());
            x += colWidth[size_t(c)] + gap;
        }
    }
    ImGui::Dummy(ImVec2(right - origin.x + 2.0f, height + 2.0f));
    // The draw list's text is not in ImGui's log (--report's panel_text): the matrix goes there
    // on one line, as the demos' header comments write it, "M = [1 0 0 t_x; 0 1 0 t_y; …]".
    std::string line = nameW > 0.0f ? std::string(name) + " = [" : std::string("[");
    for (int i = 0; i < rows * cols; ++i) line += (i == 0 ? "" : i % cols == 0 ? "; " : " ") + cells[size_t(i)];
    ImGui::LogText("\n%s]", line.c_str());
}

}  // namespace

void matrix(const char* name, const glm::mat4& m, unsigned highlight, int d) {
    std::vector<std::string> cells;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) cells.push_back(num(m[c][r], d));
    bracketed(name, cells, 4, 4, highlight);
}

void matrix(const char* name, const glm::mat3& m, unsigned highlight, int d) {
    std::vector<std::string> cells;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) cells.push_back(num(m[c][r], d));
    bracketed(name, cells, 3, 3, highlight);
}

void matrixSymbolic(const char* name, const char* const* cells, int rows, int cols) {
    std::vector<std::string> s(cells, cells + rows * cols);
    bracketed(name, s, rows, cols, 0);
}

}  // namespace ms::ui
