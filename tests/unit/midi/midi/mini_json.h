// mini_json.h: just enough JSON to read the truth files (objects, arrays, numbers, strings,
// true/false/null). Test code only; throws std::runtime_error on malformed text.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace duet::test {

struct Json {
    enum Kind { Null, Bool, Number, String, Array, Object } kind = Null;
    double number = 0;
    bool boolean = false;
    std::string string;
    std::vector<Json> array;
    std::map<std::string, Json> object;

    const Json& operator[](const std::string& key) const {
        auto it = object.find(key);
        if (kind != Object || it == object.end()) throw std::runtime_error("json: no key '" + key + "'");
        return it->second;
    }
    const Json& operator[](size_t i) const {
        if (kind != Array || i >= array.size()) throw std::runtime_error("json: no index " + std::to_string(i));
        return array[i];
    }
    size_t size() const { return kind == Array ? array.size() : object.size(); }
    double num() const {
        if (kind != Number) throw std::runtime_error("json: not a number");
        return number;
    }
};

class JsonParser {
public:
    explicit JsonParser(const std::string& text) : s_(text) {}
    Json parse() {
        Json v = value();
        space();
        if (i_ != s_.size()) fail("trailing text");
        return v;
    }

private:
    [[noreturn]] void fail(const char* what) { throw std::runtime_error(std::string("json: ") + what + " at " + std::to_string(i_)); }
    void space() {
        while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == '\t')) ++i_;
    }
    bool eat(char c) {
        space();
        if (i_ < s_.size() && s_[i_] == c) return ++i_, true;
        return false;
    }
    bool word(const char* w) {
        size_t n = std::char_traits<char>::length(w);
        if (s_.compare(i_, n, w) == 0) return i_ += n, true;
        return false;
    }
    std::string text() {
        if (!eat('"')) fail("expected a string");
        std::string out;
        while (i_ < s_.size() && s_[i_] != '"') {
            char c = s_[i_++];
            if (c == '\\') {
                if (i_ >= s_.size()) fail("bad escape");
                char e = s_[i_++];
                if (e == 'n') out += '\n';
                else if (e == 't') out += '\t';
                else if (e == 'u') { i_ += 4; out += '?'; }  // not needed by the truth files
                else out += e;
            } else {
                out += c;
            }
        }
        if (i_ >= s_.size()) fail("unterminated string");
        ++i_;
        return out;
    }
    Json value() {
        space();
        if (i_ >= s_.size()) fail("unexpected end");
        Json v;
        char c = s_[i_];
        if (c == '{') {
            ++i_;
            v.kind = Json::Object;
            if (eat('}')) return v;
            do {
                std::string key = text();
                if (!eat(':')) fail("expected ':'");
                v.object[key] = value();
            } while (eat(','));
            if (!eat('}')) fail("expected '}'");
        } else if (c == '[') {
            ++i_;
            v.kind = Json::Array;
            if (eat(']')) return v;
            do v.array.push_back(value());
            while (eat(','));
            if (!eat(']')) fail("expected ']'");
        } else if (c == '"') {
            v.kind = Json::String;
            v.string = text();
        } else if (word("true")) {
            v.kind = Json::Bool, v.boolean = true;
        } else if (word("false")) {
            v.kind = Json::Bool;
        } else if (word("null")) {
        } else {
            size_t used = 0;
            try {
                v.number = std::stod(s_.substr(i_, 40), &used);
            } catch (const std::exception&) {
                fail("expected a value");
            }
            v.kind = Json::Number;
            i_ += used;
        }
        return v;
    }

    const std::string& s_;
    size_t i_ = 0;
};

inline Json parse_json(const std::string& text) { return JsonParser(text).parse(); }

} // namespace duet::test
