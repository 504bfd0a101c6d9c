// xml_util.h: strict reading of the danceplan plug-in's XML files on top of tinyxml2.
//
// Every reader takes the file's bytes and the path to name in messages. Messages read
// "path:line: <Element>: what was wrong (expected what)". Values are parsed exactly (no
// trailing junk, no "inf"); unknown attributes and elements are refused with the valid names.
#pragma once

#include "duet/text.h"  // same_ignoring_case
#include "duet/danceplan.h"

#include <tinyxml2.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

namespace duet::danceplan {

// Inputs larger than this are refused before parsing (the biggest real plan, an hour of
// beats, is under 3 MB).
constexpr size_t kMaxXmlBytes = size_t(16) << 20;
// Longest move, combo or category name accepted.
constexpr size_t kMaxNameLength = 200;

// A parsed document and the path its messages name.
class XmlFile {
public:
    // Parses `bytes`; throws duet::Error for oversized input, NUL bytes, malformed XML,
    // nesting deeper than tinyxml2's limit, or a root element other than `root_name`.
    XmlFile(std::string_view bytes, std::string path, const char* root_name);
    const tinyxml2::XMLElement& root() const { return *root_; }
    const std::string& path() const { return path_; }

    // "path:line: <Name>: message" for an element.
    std::string at(const tinyxml2::XMLElement& e, std::string_view message) const;
    [[noreturn]] void fail(const tinyxml2::XMLElement& e, std::string_view message) const;

    // Refuses attributes not in `known` ("unknown attribute 'Fot' (did you mean 'Foot'?; expected
    // one of: ...)") and text other than white space inside `e`.
    void check_attributes(const tinyxml2::XMLElement& e, std::initializer_list<const char*> known) const;
    // Calls fn(child) for each child element, refusing names not in `known` and non-blank text.
    template <class Fn>
    void for_each_child(const tinyxml2::XMLElement& e, std::initializer_list<const char*> known, Fn&& fn) const;

    // A required name attribute: non-empty, at most kMaxNameLength bytes, no control characters.
    std::string name(const tinyxml2::XMLElement& e, const char* attr) const;
    // A required integer in [min, max].
    int integer(const tinyxml2::XMLElement& e, const char* attr, long long min, long long max) const;
    std::optional<int> opt_integer(const tinyxml2::XMLElement& e, const char* attr, long long min, long long max) const;
    // A required finite number.
    double number(const tinyxml2::XMLElement& e, const char* attr) const;
    std::optional<double> opt_number(const tinyxml2::XMLElement& e, const char* attr) const;
    // A required word from `choices`, compared case-insensitively; returns its index.
    int choice(const tinyxml2::XMLElement& e, const char* attr, std::initializer_list<const char*> choices) const;
    // The raw attribute value, or nullopt.
    std::optional<std::string> text(const tinyxml2::XMLElement& e, const char* attr) const;

private:
    const char* required(const tinyxml2::XMLElement& e, const char* attr) const;
    void check_child(const tinyxml2::XMLNode& node, const tinyxml2::XMLElement& parent,
                     std::initializer_list<const char*> known) const;

    std::string path_;
    tinyxml2::XMLDocument doc_;
    const tinyxml2::XMLElement* root_ = nullptr;
};

// A grip name (duet/danceplan.h: palm, cup, closed; any case) from attribute `attr`; a wrong
// value fails with file:line and the valid names.
Grip read_grip(const XmlFile& f, const tinyxml2::XMLElement& e, const char* attr);

// Exact number parsing shared with the Lua side: the whole string must be the number.
bool parse_integer(std::string_view s, long long& out);
bool parse_number(std::string_view s, double& out);
// The shortest text that reads back as exactly `v` ("20", "-0.5", "0.333333").
std::string format_number(double v);

template <class Fn>
void XmlFile::for_each_child(const tinyxml2::XMLElement& e, std::initializer_list<const char*> known, Fn&& fn) const {
    for (const tinyxml2::XMLNode* n = e.FirstChild(); n; n = n->NextSibling()) {
        check_child(*n, e, known);
        if (const auto* child = n->ToElement()) fn(*child);
    }
}

} // namespace duet::danceplan
