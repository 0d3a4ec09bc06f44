// The ImGui renderer of a panel record: each item kind drawn by its widget (ui/widgets.hpp,
// ui/plot.hpp), in the record's order. The browser edition draws the same items as HTML.
#include <imgui.h>

#include <algorithm>
#include <string>

#include "app/params.hpp"
#include "app/probe.hpp"
#include "app/record.hpp"
#include "ui/plot.hpp"
#include "ui/widgets.hpp"

namespace ms::panel {

namespace {

// Room for a matrix's columns ("-0.00" and its gap each) and its brackets after the last item.
bool besideFits(const Item& matrix) {
    const std::string column = "-0." + std::string(size_t(std::max(matrix.decimals, 0)), '0') + "  ";
    const float width = float(matrix.size) * ImGui::CalcTextSize(column.c_str()).x + ImGui::GetFontSize();
    return ImGui::GetContentRegionAvail().x - ImGui::GetItemRectSize().x > width;
}

// A label, then its buttons on the same line (from `column` font heights when given).
Action drawButtons(const Item& item) {
    Action used;
    ImGui::PushID(item.key.c_str());
    if (!item.text.empty()) {
        ImGui::TextUnformatted(item.text.c_str());
        if (!item.buttons.empty()) ImGui::SameLine(item.column > 0.0f ? ImGui::GetFontSize() * item.column : 0.0f);
    }
    for (size_t i = 0; i < item.buttons.size(); ++i) {
        const Button& b = item.buttons[i];
        if (i > 0) ImGui::SameLine();
        ImGui::PushID(int(i));
        if (!b.enabled) ImGui::BeginDisabled();
        bool clicked = false;
        switch (b.style) {
            case ButtonStyle::Small: clicked = ImGui::SmallButton(b.label.c_str()); break;
            case ButtonStyle::Normal: clicked = ImGui::Button(b.label.c_str()); break;
            case ButtonStyle::Up: clicked = ImGui::ArrowButton("##up", ImGuiDir_Up); break;
            case ButtonStyle::Down: clicked = ImGui::ArrowButton("##down", ImGuiDir_Down); break;
        }
        if (!b.enabled) ImGui::EndDisabled();
        if (clicked && b.enabled) used = b.action;
        ImGui::PopID();
    }
    ImGui::PopID();
    return used;
}

// The whole table where it fits; in a narrow panel (a high UI scale) tables of two columns
// each, so that no header or row name is cut. A cell with an action is a button.
Action drawTable(const Item& item) {
    Action used;
    if (!item.text.empty()) ui::heading(item.text.c_str());
    const int n = int(item.columns.size());
    if (n == 0) return used;
    const ImGuiStyle& style = ImGui::GetStyle();
    float rowW = 0.0f, colW = 0.0f;
    for (const std::string& r : item.rowLabels) rowW = std::max(rowW, ImGui::CalcTextSize(r.c_str()).x);
    for (const std::string& c : item.columns) colW = std::max(colW, ImGui::CalcTextSize(c.c_str()).x);
    const float cellPad = 2.0f * style.CellPadding.x + 1.0f;
    const bool split = n > 2 && rowW + float(n) * colW + float(n + 1) * cellPad > ImGui::GetContentRegionAvail().x;
    const int step = split ? 2 : n;
    for (int first = 0; first < n; first += step) {
        const int cols = std::min(step, n - first);
        const std::string id = item.key + "#" + std::to_string(first);
        if (!ImGui::BeginTable(id.c_str(), 1 + cols, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchProp))
            return used;
        ImGui::TableSetupColumn("");
        for (int col = first; col < first + cols; ++col) ImGui::TableSetupColumn(item.columns[size_t(col)].c_str());
        ImGui::TableHeadersRow();
        for (size_t row = 0; row < item.rowLabels.size(); ++row) {
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            ImGui::TextUnformatted(item.rowLabels[row].c_str());
            for (int col = first; col < first + cols; ++col) {
                const Cell& cell = item.table[row * size_t(n) + size_t(col)];
                ImGui::TableSetColumnIndex(col - first + 1);
                if (cell.active) ImGui::TableSetBgColor(ImGuiTableBgTarget_CellBg, IM_COL32(200, 140, 30, 140));
                if (cell.action.empty()) {
                    ImGui::TextUnformatted(cell.text.c_str());
                } else {
                    const std::string label = cell.text + "##" + std::to_string(row * size_t(n) + size_t(col));
                    if (ImGui::SmallButton(label.c_str())) used = cell.action;
                }
                if (!cell.note.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", cell.note.c_str());
            }
        }
        ImGui::EndTable();
    }
    return used;
}

}  // namespace

Action drawRecord(const Record& record) {
    Action used;
    for (const Item& item : record.items()) {
        switch (item.kind) {
            case Kind::Heading: ui::heading(item.text.c_str()); break;
            case Kind::Formula: ui::formula(item.text); break;
            case Kind::Note: ui::note(item.text); break;
            case Kind::Warning: ui::warning(item.text); break;
            case Kind::Vector:
                if (item.size == 3) ui::vector(item.text.c_str(), glm::vec3(item.vector), item.decimals);
                else ui::vector(item.text.c_str(), item.vector, item.decimals);
                break;
            case Kind::Matrix: {
                const char* name = item.text.c_str();
                if (item.beside && besideFits(item)) {  // the item before names it
                    ImGui::SameLine();
                    name = "";
                }
                if (item.size == 3) ui::matrix(name, glm::mat3(item.matrix), item.highlight, item.decimals);
                else ui::matrix(name, item.matrix, item.highlight, item.decimals);
                break;
            }
            case Kind::SymbolicMatrix: {
                std::vector<const char*> cells;
                for (const std::string& c : item.cells) cells.push_back(c.c_str());
                ui::matrixSymbolic(item.text.c_str(), cells.data(), item.rows, item.cols);
                break;
            }
            case Kind::Plot: ui::plot(item.text.c_str(), item.series, item.colors, item.yMin, item.yMax, item.t); break;
            case Kind::Readout: drawReadout(item.text); break;
            case Kind::Buttons:
                if (Action a = drawButtons(item); !a.empty()) used = std::move(a);
                break;
            case Kind::Table:
                if (Action a = drawTable(item); !a.empty()) used = std::move(a);
                break;
            case Kind::Param:
                if (item.sameLine) ImGui::SameLine();
                ImGui::PushItemWidth(-ImGui::GetFontSize() * item.labelEm);
                item.param->drawWidget();
                ImGui::PopItemWidth();
                break;
        }
        if (item.besideNextEm > 0.0f && ImGui::GetContentRegionAvail().x > item.besideNextEm * ImGui::GetFontSize())
            ImGui::SameLine();
    }
    return used;
}

}  // namespace ms::panel

namespace ms {

// The probe's readout in the ImGui panel (app/probe.hpp).
void drawReadout(const std::string& text) {
    for (std::size_t a = 0, b; a < text.size(); a = b + 1) {
        b = text.find('\n', a);
        if (b == std::string::npos) b = text.size();
        const std::string line = text.substr(a, b - a);
        if (line.rfind("! ", 0) == 0) ui::warning(line.substr(2));
        else ui::formula(line);
    }
}

}  // namespace ms
