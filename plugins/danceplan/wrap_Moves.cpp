// wrap_Moves.cpp: the duet.Moves class (a loaded moves file).
#include "duet/luax.h"
#include "wrap_danceplan.h"

namespace duet::danceplan {

namespace {

const MoveSet& self(lua_State* L) { return *lua::check_object<MoveSet>(L, 1); }

void push_names(lua_State* L, const std::vector<std::string>& names) {
    lua_createtable(L, int(names.size()), 0);
    for (size_t i = 0; i < names.size(); ++i) {
        lua_pushlstring(L, names[i].data(), names[i].size());
        lua_rawseti(L, -2, lua_Integer(i + 1));
    }
}

int w_Moves_leader(lua_State* L) {
    return lua::guard(L, [&] {
        push_names(L, self(L).leader_names());
        return 1;
    });
}

int w_Moves_partner(lua_State* L) {
    return lua::guard(L, [&] {
        push_names(L, self(L).partner_names());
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
        lua::set_field(L, "type", m->type);
        lua::set_field(L, "group", group_name(m->group));
        lua::set_field(L, "size_x", m->size_x);
        lua::set_field(L, "size_z", m->size_z);
        lua::set_field(L, "beats", m->beats);
        lua_createtable(L, m->beats, 0);
        for (int b = 1; b <= m->beats; ++b) {
            PlanStep s = resolve_step(*m, b);
            lua_createtable(L, 0, 7);
            lua::set_field(L, "beat", b);
            lua::set_field(L, "foot", s.foot);
            lua::set_field(L, "x", s.x);
            lua::set_field(L, "z", s.z);
            lua::set_field(L, "rot", s.rot);
            lua::set_field(L, "ik", ik_hand_name(s.ik.hand));
            lua::set_field(L, "ik_target", s.ik.target);
            lua_rawseti(L, -2, b);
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

} // namespace

void define_moves_class(lua_State* L) {
    lua::define_class<MoveSet>(L, kMethods);
    luaL_getmetatable(L, lua::class_name<MoveSet>);
    lua_pushcfunction(L, w_Moves_tostring);
    lua_setfield(L, -2, "__tostring");
    lua_pop(L, 1);
}

} // namespace duet::danceplan
