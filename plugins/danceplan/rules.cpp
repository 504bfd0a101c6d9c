// rules.cpp: reading a rules file (<DanceRules>).
#include "rules.h"

#include "xml_util.h"

namespace duet::danceplan {

using tinyxml2::XMLElement;

const GraphMove* Rules::find(std::string_view type) const {
    int i = index(type);
    return i < 0 ? nullptr : &graph[size_t(i)];
}
int Rules::index(std::string_view type) const {
    auto it = by_type.find(type);
    return it == by_type.end() ? -1 : it->second;
}
std::vector<std::string> Rules::names() const {
    std::vector<std::string> v;
    for (const auto& m : graph) v.push_back(m.type);
    return v;
}
int Rules::category(std::string_view type) const {
    for (size_t i = 0; i < categories.size(); ++i)
        if (same_ignoring_case(categories[i].type, type)) return int(i);
    return -1;
}
std::vector<std::string> Rules::category_names() const {
    std::vector<std::string> v;
    for (const auto& c : categories) v.push_back(c.type);
    return v;
}

namespace {

constexpr int kMaxCount = 1 << 30;

// A count attribute (Nodes, Edges, Matches, Total, Moves): checked against the content later.
struct Count {
    const char* attr;
    std::optional<int> value;
};

void check_count(const XmlFile& f, const XMLElement& e, const Count& c, size_t actual, const char* what,
                 std::vector<Problem>& out) {
    if (c.value && size_t(*c.value) != actual)
        out.push_back(warning_problem(f.at(e, std::string(c.attr) + "=\"" + std::to_string(*c.value) + "\" but it holds " +
                                                  std::to_string(actual) + " " + what)));
}

void read_names(const XmlFile& f, const XMLElement& list, const char* child, std::vector<NameRef>& out) {
    f.check_attributes(list, {});
    f.for_each_child(list, {child}, [&](const XMLElement& e) {
        f.check_attributes(e, {"Type"});
        out.push_back({f.name(e, "Type"), e.GetLineNum()});
    });
}

GraphMove read_graph_move(const XmlFile& f, const XMLElement& e, std::vector<Problem>& problems) {
    f.check_attributes(e, {"Type", "Active", "IK", "Edges", "Matches"});
    GraphMove m;
    m.line = e.GetLineNum();
    m.type = f.name(e, "Type");
    m.active = e.Attribute("Active") ? f.choice(e, "Active", {"True", "False"}) == 0 : true;
    m.ik = e.Attribute("IK") ? f.choice(e, "IK", {"On", "Off"}) == 0 : true;
    Count edges{"Edges", f.opt_integer(e, "Edges", 0, kMaxCount)};
    Count matches{"Matches", f.opt_integer(e, "Matches", 0, kMaxCount)};
    bool seen_edges = false, seen_matches = false;
    f.for_each_child(e, {"Edges", "Matches"}, [&](const XMLElement& c) {
        bool is_edges = std::string_view(c.Name()) == "Edges";
        bool& seen = is_edges ? seen_edges : seen_matches;
        if (seen) f.fail(c, "second <" + std::string(c.Name()) + "> in move " + m.type + " (expected at most one)");
        seen = true;
        read_names(f, c, is_edges ? "Edge" : "Match", is_edges ? m.edges : m.matches);
    });
    check_count(f, e, edges, m.edges.size(), "<Edge> elements", problems);
    check_count(f, e, matches, m.matches.size(), "<Match> elements", problems);
    return m;
}

Combo read_combo(const XmlFile& f, const XMLElement& e, std::vector<Problem>& problems) {
    f.check_attributes(e, {"Name", "Moves"});
    Combo c;
    c.line = e.GetLineNum();
    c.name = f.name(e, "Name");
    Count count{"Moves", f.opt_integer(e, "Moves", 0, kMaxCount)};
    f.for_each_child(e, {"Move"}, [&](const XMLElement& m) {
        f.check_attributes(m, {"Type", "Times"});
        ComboMove cm;
        cm.line = m.GetLineNum();
        cm.type = f.name(m, "Type");
        cm.times = m.Attribute("Times") ? f.integer(m, "Times", 1, kMaxTimes) : 1;
        c.moves.push_back(std::move(cm));
    });
    if (c.moves.empty()) f.fail(e, "combination " + c.name + " has no <Move> (expected at least one)");
    check_count(f, e, count, c.moves.size(), "<Move> elements", problems);
    return c;
}

} // namespace

Rules load_rules(std::string_view bytes, const std::string& path) {
    XmlFile f(bytes, path, "DanceRules");
    Rules r;
    r.path = path;
    f.check_attributes(f.root(), {});
    bool seen_graph = false, seen_combinations = false;
    f.for_each_child(f.root(), {"MoveGraph", "Combinations"}, [&](const XMLElement& section) {
        bool is_graph = std::string_view(section.Name()) == "MoveGraph";
        bool& seen = is_graph ? seen_graph : seen_combinations;
        if (seen) f.fail(section, "second <" + std::string(section.Name()) + "> (expected at most one)");
        seen = true;
        if (is_graph) {
            f.check_attributes(section, {"Nodes"});
            Count nodes{"Nodes", f.opt_integer(section, "Nodes", 0, kMaxCount)};
            f.for_each_child(section, {"Move"}, [&](const XMLElement& e) {
                GraphMove m = read_graph_move(f, e, r.problems);
                if (const GraphMove* other = r.find(m.type))
                    f.fail(e, "duplicate move type " + m.type + " (first on line " + std::to_string(other->line) +
                                  "; expected every type once)");
                r.by_type.emplace(m.type, int(r.graph.size()));
                r.graph.push_back(std::move(m));
            });
            check_count(f, section, nodes, r.graph.size(), "moves", r.problems);
            return;
        }
        f.check_attributes(section, {});
        f.for_each_child(section, {"Category"}, [&](const XMLElement& e) {
            f.check_attributes(e, {"Type", "Total"});
            Category c;
            c.line = e.GetLineNum();
            c.type = f.name(e, "Type");
            int other = r.category(c.type);
            if (other >= 0)
                f.fail(e, "duplicate category " + c.type + " (first on line " + std::to_string(r.categories[size_t(other)].line) +
                              "; expected every category once)");
            Count total{"Total", f.opt_integer(e, "Total", 0, kMaxCount)};
            f.for_each_child(e, {"Combo"}, [&](const XMLElement& ce) { c.combos.push_back(read_combo(f, ce, r.problems)); });
            check_count(f, e, total, c.combos.size(), "combinations", r.problems);
            r.categories.push_back(std::move(c));
        });
    });
    if (r.graph.empty()) f.fail(f.root(), "no moves in the <MoveGraph> (expected at least one <Move>)");
    return r;
}

} // namespace duet::danceplan
