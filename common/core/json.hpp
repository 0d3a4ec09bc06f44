// A small JSON value, written out for --report: objects keep the order their keys were
// set in (a report reads top to bottom like the panel), numbers are written so that they
// read back to the same float, and a value that is not finite is written as null (JSON
// has no NaN; 0.05f is written 0.05, not 0.0500000007). Matrices are written as their rows, as the course writes them:
// [[m00, m01, m02, m03], [m10, ...], ...] with m_rc the entry of row r, column c.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <utility>
#include <vector>

namespace ms::json {

class Value {
public:
    enum class Kind { Null, Bool, Number, String, Array, Object };

    Value() = default;  // null
    Value(bool b) : kind_(Kind::Bool), bool_(b) {}
    Value(int n) : kind_(Kind::Number), number_(double(n)) {}
    Value(long n) : kind_(Kind::Number), number_(double(n)) {}
    Value(unsigned long n) : kind_(Kind::Number), number_(double(n)) {}
    Value(float x) : kind_(Kind::Number), number_(double(x)), single_(true) {}
    Value(double x) : kind_(Kind::Number), number_(x) {}
    Value(const char* s) : kind_(Kind::String), string_(s) {}
    Value(std::string s) : kind_(Kind::String), string_(std::move(s)) {}
    Value(const glm::vec2& v);
    Value(const glm::vec3& v);
    Value(const glm::vec4& v);
    Value(const glm::ivec2& v);
    Value(const glm::mat3& m);  // rows
    Value(const glm::mat4& m);  // rows

    static Value object() { Value v; v.kind_ = Kind::Object; return v; }
    static Value array() { Value v; v.kind_ = Kind::Array; return v; }

    // Object: sets `key` (replacing an earlier value of that key) and returns the stored value,
    // so that nested objects read r["camera"]["fovy_deg"] = 45.0f.
    Value& operator[](const std::string& key);
    // Array: appends.
    Value& push(Value v);

    Kind kind() const { return kind_; }
    // Indented JSON text (two spaces), ending without a newline.
    std::string dump() const;

private:
    void write(std::string& out, int depth) const;
    Kind kind_ = Kind::Null;
    bool bool_ = false;
    double number_ = 0.0;
    bool single_ = false;  // a float: written with the fewest digits that read back to it
    std::string string_;
    std::vector<Value> items_;                          // Array
    std::vector<std::pair<std::string, Value>> fields_;  // Object
};

// Writes `value` to `path` (with a final newline), atomically (core/atomic_file); throws
// RuntimeError naming the path and the cause when it cannot be written.
void writeFile(const std::string& path, const Value& value);

}  // namespace ms::json
