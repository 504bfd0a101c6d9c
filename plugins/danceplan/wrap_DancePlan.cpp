// wrap_DancePlan.cpp: the duet.DancePlan class — saving, iterating, checking, summarizing,
// regenerating.
#include "check.h"
#include "duet/files.h"
#include "duet/luax.h"
#include "generate.h"
#include "plan_xml.h"
#include "summary.h"
#include "wrap_danceplan.h"

namespace duet::danceplan {

namespace {

const std::shared_ptr<DancePlan>& self(lua_State* L) { return lua::check_object<DancePlan>(L, 1); }

// move_beat is 1-based, as in the file.
void push_step(lua_State* L, const PlanStep& s) {
    lua::push_fields(L, {{"move", s.move}, {"move_beat", move_beat(s)}, {"foot", s.foot}, {"x", s.x}, {"z", s.z},
                         {"rot", s.rot}, {"ik", ik_hand_name(s.ik.hand)}, {"ik_target", s.ik.target}});
}

// {beat, time, leader = {...} or nil, partner = {...} or nil, leader_and, partner_and = the
// steps on the "and" after the beat, or nil}
void push_beat(lua_State* L, const DancePlan& plan, const PlanBeat& b) {
    lua_createtable(L, 0, 6);
    lua::set_fields(L, {{"beat", dance_beat(b)}, {"time", plan.time_of(b)}});
    const std::pair<const char*, const std::optional<PlanStep>*> steps[] = {
        {"leader", &b.leader}, {"partner", &b.partner}, {"leader_and", &b.leader_and}, {"partner_and", &b.partner_and}};
    for (const auto& [name, step] : steps) {
        if (!*step) continue;
        push_step(L, **step);
        lua_setfield(L, -2, name);
    }
}

// plan:save(path): writes the plan file atomically.
int w_DancePlan_save(lua_State* L) {
    return lua::guard(L, [&] {
        const DancePlan& p = *self(L);
        write_file_atomic(lua::check_string(L, 2), save_plan(p));
        return 0;
    });
}

// plan:xml(): the plan file's bytes, as plan:save would write them.
int w_DancePlan_xml(lua_State* L) {
    return lua::guard(L, [&] {
        std::string s = save_plan(*self(L));
        lua_pushlstring(L, s.data(), s.size());
        return 1;
    });
}

int beats_next(lua_State* L) {
    return lua::guard(L, [&] {
        const auto& plan = lua::check_object<DancePlan>(L, lua_upvalueindex(1));
        lua_Integer i = lua_tointeger(L, lua_upvalueindex(2));
        if (i < 0 || size_t(i) >= plan->beats.size()) return 0;
        lua_pushinteger(L, i + 1);
        lua_replace(L, lua_upvalueindex(2));
        push_beat(L, *plan, plan->beats[size_t(i)]);
        return 1;
    });
}

// for beat in plan:beats() do ... end
int w_DancePlan_beats(lua_State* L) {
    return lua::guard(L, [&] {
        self(L);
        lua_pushvalue(L, 1);
        lua_pushinteger(L, 0);
        lua_pushcclosure(L, beats_next, 2);
        return 1;
    });
}

// plan:beat(i): the i-th entry (1-based), or nil.
int w_DancePlan_beat(lua_State* L) {
    return lua::guard(L, [&] {
        const DancePlan& p = *self(L);
        long long i = lua::check_integer(L, 2);
        if (i < 1 || size_t(i) > p.beats.size()) return 0;
        push_beat(L, p, p.beats[size_t(i - 1)]);
        return 1;
    });
}

int w_DancePlan_len(lua_State* L) {
    return lua::guard(L, [&] {
        lua_pushinteger(L, lua_Integer(self(L)->beats.size()));
        return 1;
    });
}

// plan:check(rules, moves): every place the plan leaves them, as {severity, message} tables.
int w_DancePlan_check(lua_State* L) {
    return lua::guard(L, [&] {
        const DancePlan& p = *self(L);
        const auto& rules = lua::check_object<Rules>(L, 2);
        const auto& moves = lua::check_object<MoveSet>(L, 3);
        push_problems(L, check_plan(p, *rules, *moves));
        return 1;
    });
}

void push_uses(lua_State* L, const std::vector<MoveUse>& uses) {
    lua_createtable(L, 0, int(uses.size()));
    for (const MoveUse& u : uses) lua::set_field(L, u.move.c_str(), u.count);
}

// plan:summary(): {moves, beats, still_beats, song_beats, duration, seed, song,
// leader_moves = {Mambo = 3, ...}, partner_moves = {...}, warnings = {...}}
int w_DancePlan_summary(lua_State* L) {
    return lua::guard(L, [&] {
        PlanSummary s = summarize(*self(L));
        lua_createtable(L, 0, 10);
        lua::set_fields(L, {{"moves", s.moves}, {"beats", s.beats}, {"still_beats", s.still_beats},
                            {"song_beats", s.song_beats}, {"duration", s.duration}});
        if (s.seed) lua::set_field(L, "seed", (long long)*s.seed);
        if (s.song) lua::set_field(L, "song", *s.song);
        push_uses(L, s.leader_moves);
        lua_setfield(L, -2, "leader_moves");
        push_uses(L, s.partner_moves);
        lua_setfield(L, -2, "partner_moves");
        lua::push_strings(L, s.warnings);
        lua_setfield(L, -2, "warnings");
        return 1;
    });
}

// plan:regenerate_from(beat, {song, rules, moves, seed, ...}): a new plan keeping the moves
// before `beat` (1-based song beat; moved back to the start of the move holding it).
int w_DancePlan_regenerate_from(lua_State* L) {
    return lua::guard(L, [&] {
        std::shared_ptr<DancePlan> old = self(L);
        long long beat = lua::check_integer(L, 2);
        if (beat < 1) lua::arg_error(L, 2, "beat >= 1 expected");
        lua::Options o(L, 3, "plan:regenerate_from", {"song", "rules", "moves", "seed", "first", "combination_chance", "parts"});
        GenerateInput in = read_generate_input(L, o);
        int song_beat = beat > kMaxSongBeats ? kMaxSongBeats - 1 : int(beat) - 1;
        push_plan(L, std::make_shared<DancePlan>(regenerate_from_song_beat(*old, song_beat, *in.song, *in.rules, *in.moves, in.options)));
        return 1;
    });
}

int w_DancePlan_tostring(lua_State* L) {
    return lua::guard(L, [&] {
        const DancePlan& p = *self(L);
        std::string s = "duet.DancePlan: " + std::to_string(p.beats.size()) + " beats, " + std::to_string(p.moves) + " moves";
        if (p.seed) s += ", seed " + std::to_string(*p.seed);
        if (!p.source.empty()) s += " (" + p.source + ")";
        lua_pushlstring(L, s.data(), s.size());
        return 1;
    });
}

const luaL_Reg kMethods[] = {
    {"save", w_DancePlan_save},       {"xml", w_DancePlan_xml},         {"beats", w_DancePlan_beats},
    {"beat", w_DancePlan_beat},       {"check", w_DancePlan_check},     {"summary", w_DancePlan_summary},
    {"regenerate_from", w_DancePlan_regenerate_from},           {nullptr, nullptr},
};
const luaL_Reg kMetamethods[] = {{"__tostring", w_DancePlan_tostring}, {"__len", w_DancePlan_len}, {nullptr, nullptr}};

} // namespace

void define_plan_class(lua_State* L) { lua::define_class<DancePlan>(L, kMethods, kMetamethods); }

} // namespace duet::danceplan
