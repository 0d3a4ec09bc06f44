#include "core/json.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/atomic_file.hpp"

namespace ms::json {

namespace {
Value row(const float* v, int n) {
    Value a = Value::array();
    for (int i = 0; i < n; ++i) a.push(v[i]);
    return a;
}

// glm is column-major: m[c][r]. The report writes rows, as the slides do.
template <int N, typename M>
Value rows(const M& m) {
    Value a = Value::array();
    for (int r = 0; r < N; ++r) {
        Value line = Value::array();
        for (int c = 0; c < N; ++c) line.push(m[c][r]);
        a.push(std::move(line));
    }
    return a;
}

void escape(std::string& out, const std::string& s) {
    out += '"';
    for (const char ch : s) {
        switch (ch) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\n': out += "\\n"; break;
            case '\t': out += "\\t"; break;
            case '\r': out += "\\r"; break;
            default:
                if (static_cast<unsigned char>(ch) < 0x20) {
                    char buf[8];
                    std::snprintf(buf, sizeof buf, "\\u%04x", unsigned(static_cast<unsigned char>(ch)));
                    out += buf;
                } else {
                    out += ch;  // UTF-8 passes through
                }
        }
    }
    out += '"';
}

// The fewest significant digits that read back to the same value (a float: 6 to 9 digits, a
// double: 15 to 17), dot-decimal whatever the C library's LC_NUMERIC.
void number(std::string& out, double x, bool single) {
    if (!std::isfinite(x)) {
        out += "null";
        return;
    }
    if (x == 0.0) x = 0.0;  // no "-0"
    char buf[32];
    for (int digits = single ? 6 : 15; digits <= (single ? 9 : 17); ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, x);
        for (char* c = buf; *c; ++c)
            if (*c == ',') *c = '.';
        const double back = std::strtod(buf, nullptr);
        if (single ? float(back) == float(x) : back == x) break;
    }
    out += buf;
}
}  // namespace

Value::Value(const glm::vec2& v) : Value(row(&v.x, 2)) {}
Value::Value(const glm::vec3& v) : Value(row(&v.x, 3)) {}
Value::Value(const glm::vec4& v) : Value(row(&v.x, 4)) {}
Value::Value(const glm::ivec2& v) : Value(array()) {
    push(v.x);
    push(v.y);
}
Value::Value(const glm::mat3& m) : Value(rows<3>(m)) {}
Value::Value(const glm::mat4& m) : Value(rows<4>(m)) {}

Value& Value::operator[](const std::string& key) {
    if (kind_ == Kind::Null) kind_ = Kind::Object;
    for (auto& f : fields_)
        if (f.first == key) return f.second;
    fields_.emplace_back(key, Value());
    return fields_.back().second;
}

Value& Value::push(Value v) {
    if (kind_ == Kind::Null) kind_ = Kind::Array;
    items_.push_back(std::move(v));
    return items_.back();
}

std::string Value::dump() const {
    std::string out;
    write(out, 0);
    return out;
}

void Value::write(std::string& out, int depth) const {
    const std::string pad(size_t(2 * (depth + 1)), ' '), end(size_t(2 * depth), ' ');
    switch (kind_) {
        case Kind::Null: out += "null"; break;
        case Kind::Bool: out += bool_ ? "true" : "false"; break;
        case Kind::Number: number(out, number_, single_); break;
        case Kind::String: escape(out, string_); break;
        case Kind::Array: {
            // Short arrays of numbers (vectors, matrix rows) on one line.
            bool flat = items_.size() <= 4;
            for (const auto& i : items_) flat = flat && (i.kind_ == Kind::Number || i.kind_ == Kind::Null);
            out += '[';
            for (size_t i = 0; i < items_.size(); ++i) {
                out += i ? (flat ? ", " : ",\n" + pad) : (flat ? "" : "\n" + pad);
                items_[i].write(out, depth + 1);
            }
            if (!flat && !items_.empty()) out += "\n" + end;
            out += ']';
            break;
        }
        case Kind::Object: {
            out += '{';
            for (size_t i = 0; i < fields_.size(); ++i) {
                out += i ? ",\n" + pad : "\n" + pad;
                escape(out, fields_[i].first);
                out += ": ";
                fields_[i].second.write(out, depth + 1);
            }
            if (!fields_.empty()) out += "\n" + end;
            out += '}';
            break;
        }
    }
}

void writeFile(const std::string& path, const Value& value) { writeFileAtomic(path, value.dump() + "\n"); }

}  // namespace ms::json
