// xml_util.cpp: strict attribute and element reading for the rules, moves and plan files.
#include "xml_util.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <vector>

#include "duet/error.h"

namespace duet::danceplan {

using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

bool parse_integer(std::string_view s, long long& out) {
    const char* end = s.data() + s.size();
    auto r = std::from_chars(s.data(), end, out);
    return r.ec == std::errc() && r.ptr == end && !s.empty();
}

bool parse_number(std::string_view s, double& out) {
    const char* end = s.data() + s.size();
    auto r = std::from_chars(s.data(), end, out, std::chars_format::general);
    return r.ec == std::errc() && r.ptr == end && !s.empty() && std::isfinite(out);
}

std::string format_number(double v) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

static std::string join(std::initializer_list<const char*> names) {
    std::string s;
    for (const char* n : names) {
        if (!s.empty()) s += ", ";
        s += n;
    }
    return s;
}

static std::string suggestion(std::string_view name, std::initializer_list<const char*> known) {
    return did_you_mean(name, std::vector<std::string>(known.begin(), known.end()));
}

XmlFile::XmlFile(std::string_view bytes, std::string path, const char* root_name) : path_(std::move(path)) {
    if (bytes.size() > kMaxXmlBytes)
        throw Error(at_line(path_, 0, "file too large: " + std::to_string(bytes.size()) + " bytes (at most " +
                                          std::to_string(kMaxXmlBytes) + " accepted)"));
    if (const void* nul = std::memchr(bytes.data(), 0, bytes.size()))
        throw Error(at_byte(path_, static_cast<const char*>(nul) - bytes.data(), "NUL byte (expected XML text)"));
    if (doc_.Parse(bytes.data(), bytes.size()) != tinyxml2::XML_SUCCESS) {
        auto id = doc_.ErrorID();
        std::string what = id == tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED
                               ? "elements nested too deeply (at most " +
                                     std::to_string(TINYXML2_MAX_ELEMENT_DEPTH) + " levels)"
                               : std::string("malformed XML (") + tinyxml2::XMLDocument::ErrorIDToName(id) + ")";
        throw Error(at_line(path_, doc_.ErrorLineNum(), what));
    }
    root_ = doc_.RootElement();
    if (!root_) throw Error(at_line(path_, 0, std::string("no root element (expected <") + root_name + ">)"));
    if (std::strcmp(root_->Name(), root_name) != 0)
        fail(*root_, std::string("wrong root element (expected <") + root_name + ">)");
}

std::string XmlFile::at(const XMLElement& e, std::string_view message) const {
    // The element with the attribute that names it, when it has one: <Combo Name="Standard">.
    std::string tag = "<" + std::string(e.Name());
    for (const char* key : {"Type", "Name"}) {
        const char* v = e.Attribute(key);
        if (v && std::strlen(v) <= kMaxNameLength) {
            tag += std::string(" ") + key + "=\"" + v + "\"";
            break;
        }
    }
    return at_line(path_, e.GetLineNum(), tag + ">: " + std::string(message));
}

void XmlFile::fail(const XMLElement& e, std::string_view message) const { throw Error(at(e, message)); }

void XmlFile::check_attributes(const XMLElement& e, std::initializer_list<const char*> known) const {
    for (const auto* a = e.FirstAttribute(); a; a = a->Next()) {
        bool ok = false;
        for (const char* k : known) ok = ok || std::strcmp(a->Name(), k) == 0;
        if (!ok)
            fail(e, "unknown attribute '" + std::string(a->Name()) + "'" + suggestion(a->Name(), known) +
                        " (expected " + (known.size() ? "one of: " + join(known) : std::string("none")) + ")");
    }
}

void XmlFile::check_child(const XMLNode& node, const XMLElement& parent, std::initializer_list<const char*> known) const {
    if (const auto* child = node.ToElement()) {
        for (const char* k : known)
            if (std::strcmp(child->Name(), k) == 0) return;
        std::string expected = "no child elements";
        if (known.size()) {
            expected = "one of:";
            for (const char* k : known) expected += std::string(expected.back() == ':' ? " <" : ", <") + k + ">";
        }
        fail(*child, "unexpected element inside <" + std::string(parent.Name()) + ">" +
                         suggestion(child->Name(), known) + " (expected " + expected + ")");
    }
    if (const auto* text = node.ToText()) {
        for (const char* p = text->Value(); p && *p; ++p) {
            if (*p != ' ' && *p != '\t' && *p != '\n' && *p != '\r')
                fail(parent, "unexpected text inside the element (expected only child elements)");
        }
    }
}

const char* XmlFile::required(const XMLElement& e, const char* attr) const {
    const char* v = e.Attribute(attr);
    if (!v) fail(e, std::string("missing attribute ") + attr);
    return v;
}

std::optional<std::string> XmlFile::text(const XMLElement& e, const char* attr) const {
    const char* v = e.Attribute(attr);
    if (!v) return std::nullopt;
    return std::string(v);
}

std::string XmlFile::name(const XMLElement& e, const char* attr) const {
    std::string v = required(e, attr);
    if (v.empty()) fail(e, std::string(attr) + " is empty (expected a name)");
    if (v.size() > kMaxNameLength)
        fail(e, std::string(attr) + " is " + std::to_string(v.size()) + " bytes long (at most " +
                    std::to_string(kMaxNameLength) + ")");
    for (unsigned char c : v)
        if (c < 0x20 || c == 0x7f) fail(e, std::string(attr) + " holds a control character (expected a name)");
    return v;
}

static std::string quoted(const char* v) {
    std::string s(v);
    if (s.size() > 40) s = s.substr(0, 40) + "...";
    return "\"" + s + "\"";
}

int XmlFile::integer(const XMLElement& e, const char* attr, long long min, long long max) const {
    const char* v = required(e, attr);
    long long n = 0;
    if (!parse_integer(v, n))
        fail(e, std::string(attr) + "=" + quoted(v) + " is not an integer (expected " + std::to_string(min) +
                    ".." + std::to_string(max) + ")");
    if (n < min || n > max)
        fail(e, std::string(attr) + "=" + quoted(v) + " is out of range (expected " + std::to_string(min) + ".." +
                    std::to_string(max) + ")");
    return int(n);
}

std::optional<int> XmlFile::opt_integer(const XMLElement& e, const char* attr, long long min, long long max) const {
    if (!e.Attribute(attr)) return std::nullopt;
    return integer(e, attr, min, max);
}

double XmlFile::number(const XMLElement& e, const char* attr) const {
    const char* v = required(e, attr);
    double d = 0;
    if (!parse_number(v, d)) fail(e, std::string(attr) + "=" + quoted(v) + " is not a number (expected a finite decimal number)");
    return d;
}

std::optional<double> XmlFile::opt_number(const XMLElement& e, const char* attr) const {
    if (!e.Attribute(attr)) return std::nullopt;
    return number(e, attr);
}

int XmlFile::choice(const XMLElement& e, const char* attr, std::initializer_list<const char*> choices) const {
    const char* v = required(e, attr);
    int i = 0;
    for (const char* c : choices) {
        if (same_ignoring_case(v, c)) return i;
        ++i;
    }
    fail(e, std::string(attr) + "=" + quoted(v) + " (expected one of: " + join(choices) + ")");
}

Grip read_grip(const XmlFile& f, const XMLElement& e, const char* attr) {
    static constexpr Grip grips[] = {Grip::Palm, Grip::Cup, Grip::Closed};
    return grips[f.choice(e, attr, {"palm", "cup", "closed"})];
}

} // namespace duet::danceplan
