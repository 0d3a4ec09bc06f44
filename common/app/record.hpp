// The panel as a record: what a demo shows of its mathematics, written as data. A demo fills
// one Record from its derived state (Demo::describe); renderers draw it: the ImGui panel
// (app/record_panel.cpp) and --report (recordReport below), so that every value the panel
// shows is in the report by construction, under the item's stable key.
//
//   void describe(ms::panel::Record& r) const override {
//       r.heading("class", _("The point A and its class"));
//       r.formula("A", "A = " + ui::tuple(a_), a_);     // a line, and its raw numbers: values.A
//       r.value("k", k_);                               // a number for --report only
//       if (derived_.atInfinity) r.warning("infinity", _("w = 0: a point at infinity"));
//       r.matrix("T", "T", derived_.T);                 // the slides' bracket layout; values.T
//   }
//
// Keys are unique in a record (a second use throws: two items would share one report key);
// a key with dots nests ("projective.meets_plane" is values.projective.meets_plane).
//
// The few controls a demo needs beyond its parameters are data too: a button or a table cell
// carries an Action (go to a preset, or write some parameters as one change), which the
// renderer hands back to the framework (App::applyAction) instead of running demo code:
//
//   r.buttons("steps.1", "S2 = R_j(β)", {{"↑", panel::Action::setting({{"slot_1", "3"}, {"slot_2", "1"}}),
//                                        panel::ButtonStyle::Up}}, 7.0f);
//   r.table("synthesis", _("Synthesis"), {"Euler", ...}, {"Continuity", ...},
//           {{"Non", panel::Action::toPreset("path-euler-jump"), _("The angles jump."), false}, ...});
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "core/json.hpp"

namespace ms {
class Param;
}

namespace ms::panel {

// The item kinds, one renderer case each.
enum class Kind {
    Heading,         // a section title
    Formula,         // a line of mathematics with today's numbers
    Note,            // a muted explanation
    Warning,         // a highlighted case (infinity, a singular matrix...)
    Vector,          // "name = (x, y, z[, w])", the name given, the numbers formatted by the renderer
    Matrix,          // rows between brackets (3 × 3 or 4 × 4), some cells highlighted
    SymbolicMatrix,  // cells as text ("cos α"), rows × cols
    Plot,            // curves over t in [0, 1], a marker at t
    Readout,         // the pixel probe's lines (app/probe.hpp), those starting "! " warnings
    Buttons,         // a label, then a row of buttons, each an Action
    Table,           // rows × columns of cells, each maybe an Action, a note (tooltip), active
    Param,           // a parameter's widget, placed beside the mathematics it changes
};
// "heading", "formula", ...: the kind's name in --report.
const char* kindName(Kind kind);

// What a control asks for when used: go to a preset (as PageDown would), or write these
// parameters (NAME, value as --set takes it), in order, as one change. Empty: nothing.
struct Action {
    std::string preset;
    std::vector<std::pair<std::string, std::string>> set;
    static Action toPreset(std::string name) { return {std::move(name), {}}; }
    static Action setting(std::vector<std::pair<std::string, std::string>> values) { return {"", std::move(values)}; }
    bool empty() const { return preset.empty() && set.empty(); }
};
// {"preset": NAME} or {"set": {NAME: VALUE, ...}} (null when empty), as --report and the browser read it.
json::Value actionJson(const Action& action);

// How a button looks in the ImGui panel (the browser draws the label): a small button, a full
// one, or an arrow (its label then only for the report and the browser).
enum class ButtonStyle { Small, Normal, Up, Down };
struct Button {
    std::string label;
    Action action;
    ButtonStyle style = ButtonStyle::Small;
    bool enabled = true;  // drawn, but does nothing (greyed)
};
struct Cell {
    std::string text;
    Action action;       // empty: plain text
    std::string note;    // shown on hover (the browser: title), empty for none
    bool active = false; // highlighted (the cell the current preset shows)
};

struct Item {
    Kind kind = Kind::Formula;
    std::string key;    // stable, unique in the record
    std::string text;   // the line; a vector's, matrix's or plot's name
    json::Value value;  // the raw numbers behind the text (null: none), also written to values.KEY
    // Vector and Matrix: the numbers as the renderer formats them.
    int size = 0;       // a vector's 3 or 4 components, a matrix's 3 or 4 rows
    glm::vec4 vector{0.0f};
    glm::mat4 matrix{1.0f};
    unsigned highlight = 0;  // matrix cells painted (row-major bits: bit r*4+c)
    int decimals = 2;
    bool beside = false;     // a matrix drawn on the previous item's line when it fits there (Record::beside)
    // SymbolicMatrix: the cells, row-major.
    std::vector<std::string> cells;
    int rows = 0, cols = 0;
    // Plot: series[s][i] is curve s at t = i / (n − 1).
    std::vector<std::vector<float>> series;
    std::vector<glm::vec3> colors;
    float yMin = 0.0f, yMax = 1.0f, t = 0.0f;
    // Buttons: the row after the label, from `column` (in font heights; 0: just after it).
    std::vector<Button> buttons;
    float column = 0.0f;
    // Table: the column headers, the row labels, and rows × columns cells, row-major.
    std::vector<std::string> columns, rowLabels;
    std::vector<Cell> table;
    // Param: the parameter, on the previous item's line or not, the room left for its label.
    Param* param = nullptr;
    bool sameLine = false;
    float labelEm = 7.0f;
    // Layout: > 0, the next item goes on this one's line when the panel has at least this many
    // font heights left after it (the slide's symbols and today's numbers side by side), else below.
    float besideNextEm = 0.0f;
};

class Record {
public:
    void clear();
    // Text items. `value`, when given, is the line's raw numbers: --report writes it as values.KEY.
    void heading(const std::string& key, const std::string& text);
    void formula(const std::string& key, const std::string& text, json::Value value = {});
    void note(const std::string& key, const std::string& text);
    void warning(const std::string& key, const std::string& text, json::Value value = {});
    // Numbers the renderer formats (and values.KEY, unless `report` is false: a vector shown
    // for the eye whose value the report does not carry under that key).
    void vector(const std::string& key, const std::string& name, const glm::vec3& v, int decimals = 2,
                bool report = true);
    void vector(const std::string& key, const std::string& name, const glm::vec4& v, int decimals = 2,
                bool report = true);
    void matrix(const std::string& key, const std::string& name, const glm::mat4& m, unsigned highlight = 0,
                int decimals = 2, bool report = true);
    void matrix(const std::string& key, const std::string& name, const glm::mat3& m, unsigned highlight = 0,
                int decimals = 2, bool report = true);
    void symbolicMatrix(const std::string& key, const std::string& name, std::vector<std::string> cells, int rows,
                        int cols);
    void plot(const std::string& key, const std::string& title, std::vector<std::vector<float>> series,
              std::vector<glm::vec3> colors, float yMin, float yMax, float t);
    // A label and a row of buttons (the label may be empty: the buttons alone).
    void buttons(const std::string& key, const std::string& text, std::vector<Button> buttons, float column = 0.0f);
    // A table: `columns` headers, `rowLabels` the first column, cells row-major (rows × columns).
    void table(const std::string& key, const std::string& title, std::vector<std::string> columns,
               std::vector<std::string> rowLabels, std::vector<Cell> cells);
    // The pixel probe's readout (ProbeReadout: its text, and its values as values.KEY).
    void readout(const std::string& key, const std::string& text, json::Value value);
    // The last item, a matrix, drawn on the previous item's line when the panel has room for it
    // there (its name then left out: the item before names both, as "T = [symbols] [numbers]"),
    // else below it with its name.
    void beside();
    // A parameter's widget here, among the items, rather than in the panel's Parameters section
    // (declare it hidden()): `sameLine` puts it on the previous item's line, `labelEm` is the room
    // kept for its label, in font sizes (the Parameters section's 7). Its key is its name.
    void param(Param& param, bool sameLine = false, float labelEm = 7.0f);
    // A value for --report only (values.KEY), beside the items: a flag, an object of cases.
    void value(const std::string& key, json::Value v);
    // The next item beside the last one, on its line, when `minWidthEm` font heights are left
    // after it (a layout hint: a narrow panel, or a renderer without it, puts it below).
    void besideNext(float minWidthEm);

    const std::vector<Item>& items() const { return items_; }
    // Every value of the record (items' and value()'s), by key, in the order they were given.
    const json::Value& values() const { return values_; }

private:
    Item& add(Kind kind, const std::string& key, const std::string& text);
    json::Value& valueSlot(const std::string& key);
    std::vector<Item> items_;
    std::vector<std::string> valueKeys_;
    json::Value values_ = json::Value::object();
};

// The record's items as --report's "panel": an object by item key, each {kind, text[, value]}
// (a symbolic matrix's cells, a plot's series, a parameter's name), in the panel's order.
json::Value recordReport(const Record& record);
// The record in the ImGui panel, item by item with ui/widgets.hpp (app/record_panel.cpp).
// Returns the action of the control used this frame (empty: none), for the framework to apply.
Action drawRecord(const Record& record);

}  // namespace ms::panel
