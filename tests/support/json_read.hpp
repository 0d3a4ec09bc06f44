// Reads the JSON a demo's --report writes, for the tests: an independent reader (it shares no
// code with common/core/json.cpp, which writes it). Whole documents only; throws
// std::runtime_error naming the offset on malformed text.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ms::test {

struct Json {
    enum class Kind { Null, Bool, Number, String, Array, Object } kind = Kind::Null;
    bool boolean = false;
    double number = 0.0;
    std::string string;
    std::vector<Json> items;
    std::map<std::string, Json> fields;

    bool has(const std::string& key) const { return kind == Kind::Object && fields.count(key) > 0; }
    // Throws std::runtime_error naming the missing key or index.
    const Json& operator[](const std::string& key) const;
    const Json& operator[](size_t index) const;
    // Follows "a.b.2.c" (numbers index arrays).
    const Json& at(const std::string& dottedPath) const;
    double num() const;
};

Json parseJson(const std::string& text);
Json readJsonFile(const std::string& path);

}  // namespace ms::test
