// wrap_Rules.cpp: the duet.Rules class (a loaded rules file).
#include "duet/luax.h"
#include "wrap_danceplan.h"

namespace duet::danceplan {

namespace {

const Rules& self(lua_State* L) { return *lua::check_object<Rules>(L, 1); }

// rules:moves(): the move graph's move names, in file order.
int w_Rules_moves(lua_State* L) {
    return lua::guard(L, [&] {
        lua::push_strings(L, self(L).names());
        return 1;
    });
}

// rules:categories(): the category (time group) names, in file order.
int w_Rules_categories(lua_State* L) {
    return lua::guard(L, [&] {
        lua::push_strings(L, self(L).category_names());
        return 1;
    });
}

// rules:edges(move) / rules:matches(move): the names an <Edge> / <Match> of a move gives.
int names_of(lua_State* L, bool edges) {
    return lua::guard(L, [&] {
        const Rules& r = self(L);
        std::string type = lua::check_string(L, 2);
        const GraphMove* m = r.find(type);
        if (!m) lua::arg_error(L, 2, type + ": no such move" + did_you_mean(type, r.names()));
        std::vector<std::string> names;
        for (const NameRef& n : edges ? m->edges : m->matches) names.push_back(n.name);
        lua::push_strings(L, names);
        return 1;
    });
}
int w_Rules_edges(lua_State* L) { return names_of(L, true); }
int w_Rules_matches(lua_State* L) { return names_of(L, false); }

// rules:music(): the dance's music as its root declares it, { min_bpm, max_bpm, numerator,
// denominator, count, line }; a field the file leaves out is nil (docs/formats.md, "Rules").
int w_Rules_music(lua_State* L) {
    return lua::guard(L, [&] {
        const Rules& r = self(L);
        const DanceMusic& m = r.music;
        lua_createtable(L, 0, 6);
        if (m.min_bpm) lua::set_field(L, "min_bpm", *m.min_bpm);
        if (m.max_bpm) lua::set_field(L, "max_bpm", *m.max_bpm);
        if (m.numerator) lua::set_field(L, "numerator", *m.numerator);
        if (m.denominator) lua::set_field(L, "denominator", *m.denominator);
        if (m.count) lua::set_field(L, "count", *m.count);
        lua::set_field(L, "line", r.line);
        return 1;
    });
}

int w_Rules_path(lua_State* L) {
    return lua::guard(L, [&] {
        lua_pushstring(L, self(L).path.c_str());
        return 1;
    });
}

int w_Rules_tostring(lua_State* L) {
    return lua::guard(L, [&] {
        const Rules& r = self(L);
        lua_pushfstring(L, "duet.Rules: %s (%d moves, %d categories)", r.path.c_str(), int(r.graph.size()),
                        int(r.categories.size()));
        return 1;
    });
}

const luaL_Reg kMethods[] = {
    {"moves", w_Rules_moves}, {"categories", w_Rules_categories}, {"edges", w_Rules_edges},
    {"matches", w_Rules_matches}, {"music", w_Rules_music}, {"path", w_Rules_path}, {nullptr, nullptr},
};

const luaL_Reg kMetamethods[] = {{"__tostring", w_Rules_tostring}, {nullptr, nullptr}};

} // namespace

void define_rules_class(lua_State* L) { lua::define_class<Rules>(L, kMethods, kMetamethods); }

} // namespace duet::danceplan
