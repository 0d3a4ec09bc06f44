#include "json_read.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ms::test {

namespace {
struct Reader {
    const std::string& s;
    size_t i = 0;
    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error("JSON: " + what + " at offset " + std::to_string(i));
    }
    void ws() {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\n' || s[i] == '\t' || s[i] == '\r')) ++i;
    }
    bool eat(char c) {
        ws();
        if (i < s.size() && s[i] == c) {
            ++i;
            return true;
        }
        return false;
    }
    void expect(char c) {
        if (!eat(c)) fail(std::string("expected '") + c + "'");
    }
    std::string str() {
        expect('"');
        std::string out;
        while (i < s.size() && s[i] != '"') {
            if (s[i] == '\\') {
                ++i;
                if (i >= s.size()) fail("bad escape");
                const char e = s[i++];
                switch (e) {
                    case 'n': out += '\n'; break;
                    case 't': out += '\t'; break;
                    case 'r': out += '\r'; break;
                    case 'u': out += char(std::strtol(s.substr(i, 4).c_str(), nullptr, 16)); i += 4; break;
                    default: out += e;
                }
            } else {
                out += s[i++];
            }
        }
        expect('"');
        return out;
    }
    Json value() {
        ws();
        Json j;
        if (i >= s.size()) fail("unexpected end");
        const char c = s[i];
        if (c == '{') {
            ++i;
            j.kind = Json::Kind::Object;
            if (eat('}')) return j;
            do {
                ws();
                const std::string k = str();
                expect(':');
                if (j.fields.count(k)) fail("duplicate key '" + k + "'");
                j.fields[k] = value();
            } while (eat(','));
            expect('}');
        } else if (c == '[') {
            ++i;
            j.kind = Json::Kind::Array;
            if (eat(']')) return j;
            do j.items.push_back(value());
            while (eat(','));
            expect(']');
        } else if (c == '"') {
            j.kind = Json::Kind::String;
            j.string = str();
        } else if (s.compare(i, 4, "true") == 0 || s.compare(i, 5, "false") == 0) {
            j.kind = Json::Kind::Bool;
            j.boolean = s[i] == 't';
            i += j.boolean ? 4 : 5;
        } else if (s.compare(i, 4, "null") == 0) {
            i += 4;
        } else {
            char* end = nullptr;
            j.kind = Json::Kind::Number;
            j.number = std::strtod(s.c_str() + i, &end);
            if (end == s.c_str() + i) fail("unexpected character");
            i = size_t(end - s.c_str());
        }
        return j;
    }
};
}  // namespace

const Json& Json::operator[](const std::string& key) const {
    const auto it = fields.find(key);
    if (kind != Kind::Object || it == fields.end()) throw std::runtime_error("JSON: no key '" + key + "'");
    return it->second;
}

const Json& Json::operator[](size_t index) const {
    if (kind != Kind::Array || index >= items.size())
        throw std::runtime_error("JSON: no index " + std::to_string(index));
    return items[index];
}

const Json& Json::at(const std::string& dottedPath) const {
    const Json* j = this;
    std::stringstream parts(dottedPath);
    std::string part;
    while (std::getline(parts, part, '.')) {
        if (j->kind == Kind::Array) j = &(*j)[size_t(std::stoul(part))];
        else j = &(*j)[part];
    }
    return *j;
}

double Json::num() const {
    if (kind != Kind::Number) throw std::runtime_error("JSON: not a number");
    return number;
}

Json parseJson(const std::string& text) {
    Reader r{text};
    Json j = r.value();
    r.ws();
    if (r.i != text.size()) r.fail("trailing text");
    return j;
}

Json readJsonFile(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw std::runtime_error("cannot read " + path);
    std::stringstream ss;
    ss << f.rdbuf();
    return parseJson(ss.str());
}

}  // namespace ms::test
