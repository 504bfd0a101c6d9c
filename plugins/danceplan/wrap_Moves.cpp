// wrap_Moves.cpp: the duet.Moves class (a loaded moves file).
#include "duet/luax.h"
#include "wrap_danceplan.h"

namespace duet::danceplan {

namespace {

const MoveSet& self(lua_State* L) { return *lua::check_object<MoveSet>(L, 1); }

int w_Moves_leader(lua_State* L) {
    return lua::guard(L, [&] {
        lua::push_strings(L, self(L).leader_names());
        return 1;
    });
}

int w_Moves_partner(lua_State* L) {
    return lua::guard(L, [&] {
        lua::push_strings(L, self(L).partner_names());
        return 1;
    });
}

// moves:move(type): {type, group, size_x, size_z, beats, steps = {{beat, foot, x, z, rot, ik}...}}
// with the step coordinates resolved (direction x size).
int w_Moves_move(lua_State* L) {
    return lua::guard(L, [&] {
        const MoveSet& set = self(L);
        std::string type = lua::check_string(L, 2);
        const Move* m = set.find(type);
        if (!m) {
            std::vector<std::string> all = set.leader_names();
            for (auto& p : set.partner_names()) all.push_back(p);
            lua::arg_error(L, 2, type + ": no such move" + did_you_mean(type, all));
        }
        lua_createtable(L, 0, 6);
        lua::set_fields(L, {{"type", m->type}, {"group", group_name(m->group)}, {"size_x", m->size_x},
                            {"size_z", m->size_z}, {"beats", m->beats}});
        lua_createtable(L, m->beats, 0);
        for (int b = 0; b < m->beats; ++b) {
            PlanStep s = resolve_step_on(*m, b);
            lua::push_fields(L, {{"beat", move_beat(s)}, {"foot", s.foot}, {"x", s.x}, {"z", s.z}, {"rot", s.rot},
                                 {"ik", ik_hand_name(s.ik.hand)}, {"ik_target", s.ik.target}});
            lua_rawseti(L, -2, move_beat(s));  // Lua counts the steps from 1, as the file does
        }
        lua_setfield(L, -2, "steps");
        return 1;
    });
}

int w_Moves_tostring(lua_State* L) {
    return lua::guard(L, [&] {
        const MoveSet& m = self(L);
        lua_pushfstring(L, "duet.Moves: %s (%d leader, %d partner moves)", m.path.c_str(), int(m.leader_names().size()),
                        int(m.partner_names().size()));
        return 1;
    });
}

const luaL_Reg kMethods[] = {
    {"leader", w_Moves_leader}, {"partner", w_Moves_partner}, {"move", w_Moves_move}, {nullptr, nullptr},
};

const luaL_Reg kMetamethods[] = {{"__tostring", w_Moves_tostring}, {nullptr, nullptr}};

} // namespace

void define_moves_class(lua_State* L) { lua::define_class<MoveSet>(L, kMethods, kMetamethods); }

} // namespace duet::danceplan
