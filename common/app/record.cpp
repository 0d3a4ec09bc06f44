#include "app/record.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "app/params.hpp"
#include "core/language.hpp"

namespace ms::panel {

const char* kindName(Kind kind) {
    switch (kind) {
        case Kind::Heading: return "heading";
        case Kind::Formula: return "formula";
        case Kind::Note: return "note";
        case Kind::Warning: return "warning";
        case Kind::Vector: return "vector";
        case Kind::Matrix: return "matrix";
        case Kind::SymbolicMatrix: return "symbolic_matrix";
        case Kind::Plot: return "plot";
        case Kind::Readout: return "readout";
        case Kind::Buttons: return "buttons";
        case Kind::Table: return "table";
        case Kind::Param: return "param";
    }
    return "";
}

void Record::clear() {
    items_.clear();
    valueKeys_.clear();
    values_ = json::Value::object();
}

// A programming error, not a user's: two items under one key would give the report one value for two.
Item& Record::add(Kind kind, const std::string& key, const std::string& text) {
    if (key.empty()) throw std::logic_error("panel record: an item without a key (\"" + text + "\")");
    for (const Item& i : items_)
        if (i.key == key) throw std::logic_error("panel record: two items with the key \"" + key + "\"");
    Item& item = items_.emplace_back();
    item.kind = kind;
    item.key = key;
    item.text = text;
    return item;
}

json::Value& Record::valueSlot(const std::string& key) {
    if (std::find(valueKeys_.begin(), valueKeys_.end(), key) != valueKeys_.end())
        throw std::logic_error("panel record: two values with the key \"" + key + "\"");
    valueKeys_.push_back(key);
    json::Value* slot = &values_;
    for (size_t from = 0;;) {  // "projective.meets_plane": values_["projective"]["meets_plane"]
        const size_t dot = key.find('.', from);
        slot = &(*slot)[key.substr(from, dot == std::string::npos ? std::string::npos : dot - from)];
        if (dot == std::string::npos) return *slot;
        from = dot + 1;
    }
}

void Record::readout(const std::string& key, const std::string& text, json::Value value) {
    Item& item = add(Kind::Readout, key, text);
    valueSlot(key) = value;
    item.value = std::move(value);
}

void Record::beside() {
    if (items_.empty()) throw std::logic_error("panel record: beside() before any item");
    if (items_.back().kind != Kind::Matrix)
        throw std::logic_error("panel record: beside() after the " + std::string(kindName(items_.back().kind)) +
                               " \"" + items_.back().key + "\", not a matrix");
    items_.back().beside = true;
}

void Record::param(Param& param, bool sameLine, float labelEm) {
    Item& item = add(Kind::Param, param.name(), i18n::tr(param.displayLabel()));
    item.param = &param;
    item.sameLine = sameLine;
    item.labelEm = labelEm;
}

void Record::value(const std::string& key, json::Value v) { valueSlot(key) = std::move(v); }

void Record::besideNext(float minWidthEm) {
    if (items_.empty()) throw std::logic_error("panel record: besideNext() before any item");
    items_.back().besideNextEm = minWidthEm;
}

void Record::heading(const std::string& key, const std::string& text) { add(Kind::Heading, key, text); }

void Record::formula(const std::string& key, const std::string& text, json::Value value) {
    Item& item = add(Kind::Formula, key, text);
    if (value.kind() != json::Value::Kind::Null) valueSlot(key) = value;
    item.value = std::move(value);
}

void Record::note(const std::string& key, const std::string& text) { add(Kind::Note, key, text); }

void Record::warning(const std::string& key, const std::string& text, json::Value value) {
    Item& item = add(Kind::Warning, key, text);
    if (value.kind() != json::Value::Kind::Null) valueSlot(key) = value;
    item.value = std::move(value);
}

void Record::vector(const std::string& key, const std::string& name, const glm::vec3& v, int decimals, bool report) {
    Item& item = add(Kind::Vector, key, name);
    item.size = 3;
    item.vector = glm::vec4(v, 0.0f);
    item.decimals = decimals;
    item.value = v;
    if (report) valueSlot(key) = v;
}

void Record::vector(const std::string& key, const std::string& name, const glm::vec4& v, int decimals, bool report) {
    Item& item = add(Kind::Vector, key, name);
    item.size = 4;
    item.vector = v;
    item.decimals = decimals;
    item.value = v;
    if (report) valueSlot(key) = v;
}

void Record::matrix(const std::string& key, const std::string& name, const glm::mat4& m, unsigned highlight,
                    int decimals, bool report) {
    Item& item = add(Kind::Matrix, key, name);
    item.size = 4;
    item.matrix = m;
    item.highlight = highlight;
    item.decimals = decimals;
    item.value = m;
    if (report) valueSlot(key) = m;
}

void Record::matrix(const std::string& key, const std::string& name, const glm::mat3& m, unsigned highlight,
                    int decimals, bool report) {
    Item& item = add(Kind::Matrix, key, name);
    item.size = 3;
    item.matrix = glm::mat4(m);
    item.highlight = highlight;
    item.decimals = decimals;
    item.value = m;
    if (report) valueSlot(key) = m;
}

void Record::symbolicMatrix(const std::string& key, const std::string& name, std::vector<std::string> cells, int rows,
                            int cols) {
    if (int(cells.size()) != rows * cols)
        throw std::logic_error("panel record: the symbolic matrix \"" + key + "\" has " + std::to_string(cells.size()) +
                               " cells, not " + std::to_string(rows) + " × " + std::to_string(cols));
    Item& item = add(Kind::SymbolicMatrix, key, name);
    item.cells = std::move(cells);
    item.rows = rows;
    item.cols = cols;
}

void Record::plot(const std::string& key, const std::string& title, std::vector<std::vector<float>> series,
                  std::vector<glm::vec3> colors, float yMin, float yMax, float t) {
    Item& item = add(Kind::Plot, key, title);
    item.series = std::move(series);
    item.colors = std::move(colors);
    item.yMin = yMin;
    item.yMax = yMax;
    item.t = t;
}

void Record::buttons(const std::string& key, const std::string& text, std::vector<Button> buttons, float column) {
    Item& item = add(Kind::Buttons, key, text);
    item.buttons = std::move(buttons);
    item.column = column;
}

void Record::table(const std::string& key, const std::string& title, std::vector<std::string> columns,
                   std::vector<std::string> rowLabels, std::vector<Cell> cells) {
    if (cells.size() != columns.size() * rowLabels.size())
        throw std::logic_error("panel record: the table \"" + key + "\" has " + std::to_string(cells.size()) +
                               " cells, not " + std::to_string(rowLabels.size()) + " × " +
                               std::to_string(columns.size()));
    Item& item = add(Kind::Table, key, title);
    item.columns = std::move(columns);
    item.rowLabels = std::move(rowLabels);
    item.table = std::move(cells);
}

json::Value actionJson(const Action& action) {
    json::Value v;
    if (!action.preset.empty()) {
        v["preset"] = action.preset;
    } else if (!action.set.empty()) {
        json::Value& set = v["set"];
        set = json::Value::object();
        for (const auto& [name, value] : action.set) set[name] = value;
    }
    return v;
}

namespace {
const char* styleName(ButtonStyle style) {
    switch (style) {
        case ButtonStyle::Small: return "small";
        case ButtonStyle::Normal: return "normal";
        case ButtonStyle::Up: return "up";
        case ButtonStyle::Down: return "down";
    }
    return "";
}
}  // namespace

json::Value recordReport(const Record& record) {
    json::Value out = json::Value::object();
    for (const Item& item : record.items()) {
        json::Value& v = out[item.key];
        v["kind"] = kindName(item.kind);
        v["text"] = item.text;
        if (item.value.kind() != json::Value::Kind::Null) v["value"] = item.value;
        if (item.beside) v["beside"] = true;  // a layout hint: on the previous item's line when it fits
        if (item.besideNextEm > 0.0f) v["beside_next_em"] = item.besideNextEm;
        if (item.kind == Kind::SymbolicMatrix) {
            json::Value& rows = v["cells"];
            rows = json::Value::array();
            for (int r = 0; r < item.rows; ++r) {
                json::Value row = json::Value::array();
                for (int c = 0; c < item.cols; ++c) row.push(item.cells[size_t(r * item.cols + c)]);
                rows.push(std::move(row));
            }
        }
        if (item.kind == Kind::Param) {
            v["param"] = item.param->name();
            if (item.sameLine) v["same_line"] = true;
        }
        if (item.kind == Kind::Plot) {
            v["y_range"] = glm::vec2(item.yMin, item.yMax);
            v["t"] = item.t;
            json::Value& series = v["series"];
            series = json::Value::array();
            for (const auto& s : item.series) {
                json::Value curve = json::Value::array();
                for (float y : s) curve.push(y);
                series.push(std::move(curve));
            }
        }
        if (item.kind == Kind::Buttons) {
            json::Value& buttons = v["buttons"];
            buttons = json::Value::array();
            for (const Button& b : item.buttons) {
                json::Value button;
                button["label"] = b.label;
                button["action"] = actionJson(b.action);
                button["style"] = styleName(b.style);
                button["enabled"] = b.enabled;
                buttons.push(std::move(button));
            }
        }
        if (item.kind == Kind::Table) {
            json::Value& columns = v["columns"];
            columns = json::Value::array();
            for (const std::string& c : item.columns) columns.push(c);
            json::Value& rows = v["rows"];
            rows = json::Value::array();
            for (size_t r = 0; r < item.rowLabels.size(); ++r) {
                json::Value row;
                row["label"] = item.rowLabels[r];
                json::Value& cells = row["cells"];
                cells = json::Value::array();
                for (size_t c = 0; c < item.columns.size(); ++c) {
                    const Cell& cell = item.table[r * item.columns.size() + c];
                    json::Value out;
                    out["text"] = cell.text;
                    if (!cell.action.empty()) out["action"] = actionJson(cell.action);
                    if (!cell.note.empty()) out["note"] = cell.note;
                    out["active"] = cell.active;
                    cells.push(std::move(out));
                }
                rows.push(std::move(row));
            }
        }
    }
    return out;
}

}  // namespace ms::panel
