// wrap_danceplan.cpp: the module table and functions of require "danceplan"; the classes' methods
// are in their wrap_<Class>.cpp files.
#include "wrap_danceplan.h"

#include <algorithm>

#include "duet/files.h"
#include "duet/luax.h"
#include "duet/song.h"
#include "model.h"
#include "plan_xml.h"
#include "plugin_log.h"
#include "steady_song.h"
#include "xml_util.h"

namespace duet::danceplan {

namespace {

template <class T, class Loader>
int load_from_file(lua_State* L, Loader&& loader) {
    return lua::guard(L, [&] {
        std::string path = lua::check_string(L, 1);
        std::string bytes = read_file(path, kMaxXmlBytes);
        lua::push_object(L, std::make_shared<T>(loader(bytes, path)));
        return 1;
    });
}

template <class T, class Loader>
int load_from_string(lua_State* L, const char* default_name, Loader&& loader) {
    return lua::guard(L, [&] {
        std::string bytes = lua::check_string(L, 1);
        std::string name = lua::opt_string(L, 2, default_name);
        lua::push_object(L, std::make_shared<T>(loader(bytes, name)));
        return 1;
    });
}

// The song option: a duet.Song from the midi plug-in, or {bpm =, beats = [, beats_per_bar =]}.
std::shared_ptr<const Song> read_song(lua_State* L, const lua::Options& o) {
    o.require("song");
    int t = o.push("song");
    int idx = lua_absindex(L, -1);
    if (auto s = lua::test_object<Song>(L, idx)) {
        lua_pop(L, 1);
        return s;
    }
    if (t != LUA_TTABLE) o.fail("song", "duet.Song or table {bpm = , beats = }");
    lua::Options so(L, idx, o.function_name() + ": song", {"bpm", "beats", "beats_per_bar"});
    so.require("bpm");
    so.require("beats");
    double bpm = so.number("bpm", 120);
    long long beats = so.integer("beats", 0);
    long long per_bar = so.integer("beats_per_bar", 4);
    if (!(bpm > 0 && bpm <= 1000)) so.fail("bpm", "tempo in 0..1000 beats per minute");
    if (beats < 1 || beats > kMaxSongBeats) so.fail("beats", "beat count in 1.." + std::to_string(kMaxSongBeats));
    if (per_bar < 1 || per_bar > 64) so.fail("beats_per_bar", "beats per bar in 1..64");
    lua_pop(L, 1);
    return std::make_shared<Song>(steady_song(bpm, int(beats), int(per_bar)));
}

PartFractions read_parts(lua_State* L, const lua::Options& o) {
    PartFractions parts;
    int t = o.push("parts");
    if (t == LUA_TNIL) {
        lua_pop(L, 1);
        return parts;
    }
    if (t != LUA_TTABLE) o.fail("parts", "table {Category = end fraction, ...}");
    int idx = lua_absindex(L, -1);
    lua_pushnil(L);
    while (lua_next(L, idx) != 0) {
        if (lua_type(L, -2) != LUA_TSTRING || lua_type(L, -1) != LUA_TNUMBER)
            throw lua::ArgError(o.function_name() + ": option 'parts': expected category names with fractions, as {Intro = 0.1, Middle = 0.8}");
        parts.emplace_back(lua_tostring(L, -2), lua_tonumber(L, -1));
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    // Table order is not defined in Lua; sorted names make any message the same on every run.
    std::sort(parts.begin(), parts.end());
    return parts;
}

} // namespace

GenerateInput read_generate_input(lua_State* L, const lua::Options& o) {
    GenerateInput in;
    in.song = read_song(L, o);
    in.rules = o.object<Rules>("rules", true);
    in.moves = o.object<MoveSet>("moves", true);
    in.options.seed = uint64_t(o.integer("seed", 0));
    in.options.first = o.string("first", "");
    in.options.combination_chance = o.number("combination_chance", in.options.combination_chance);
    in.options.parts = read_parts(L, o);
    return in;
}

void push_problems(lua_State* L, const std::vector<Problem>& problems) {
    lua_createtable(L, int(problems.size()), 0);
    for (size_t i = 0; i < problems.size(); ++i) {
        lua_createtable(L, 0, 2);
        lua::set_field(L, "severity", problems[i].error() ? "error" : "warning");
        lua::set_field(L, "message", problems[i].message);
        lua_rawseti(L, -2, lua_Integer(i + 1));
    }
}

void push_plan(lua_State* L, std::shared_ptr<DancePlan> plan) {
    for (const std::string& w : plan->warnings) log_warning(w);
    lua::push_object(L, std::move(plan));
}

int w_load_rules(lua_State* L) { return load_from_file<Rules>(L, load_rules); }
int w_load_moves(lua_State* L) { return load_from_file<MoveSet>(L, load_moves); }
int w_load(lua_State* L) { return load_from_file<DancePlan>(L, load_plan); }
int w_parse_rules(lua_State* L) { return load_from_string<Rules>(L, "(rules string)", load_rules); }
int w_parse_moves(lua_State* L) { return load_from_string<MoveSet>(L, "(moves string)", load_moves); }
int w_parse(lua_State* L) { return load_from_string<DancePlan>(L, "(danceplan string)", load_plan); }

int w_generate(lua_State* L) {
    return lua::guard(L, [&] {
        lua::Options o(L, 1, "danceplan.generate", {"song", "rules", "moves", "seed", "first", "combination_chance", "parts"});
        GenerateInput in = read_generate_input(L, o);
        push_plan(L, std::make_shared<DancePlan>(generate(*in.song, *in.rules, *in.moves, in.options)));
        return 1;
    });
}

int w_lint(lua_State* L) {
    return lua::guard(L, [&] {
        const auto& rules = lua::check_object<Rules>(L, 1);
        const auto& moves = lua::check_object<MoveSet>(L, 2);
        std::string first = lua::opt_string(L, 3, "");
        push_problems(L, lint(*rules, *moves, first));
        return 1;
    });
}

int open_module(lua_State* L) {
    return lua::guard(L, [&] {
        define_rules_class(L);
        define_moves_class(L);
        define_plan_class(L);
    static const luaL_Reg functions[] = {
        {"load_rules", w_load_rules},
        {"load_moves", w_load_moves},
        {"load", w_load},
        {"parse_rules", w_parse_rules},
        {"parse_moves", w_parse_moves},
        {"parse", w_parse},
        {"generate", w_generate},
        {"lint", w_lint},
        {nullptr, nullptr},
    };
        lua::new_module(L, functions);
        return 1;
    });
}

} // namespace duet::danceplan
