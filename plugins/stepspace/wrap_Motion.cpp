// Lua binding of duet.Motion (its methods) and the module functions that make motions.
//
//   stepspace.load_bvh(path [, {scale=1, drop_tpose=false}]) -> Motion
//   stepspace.procedural_clips() -> { {name=, motion=}, ... }   (the built-in set, made in memory)
//   m:frames() m:fps() m:frame_time() m:duration() m:joints() -> names   m:tpose_first_frame()
//   m:pose(t) -> { [joint] = {x=, y=, z=, qw=, qx=, qy=, qz=} }           (world, cm; t in seconds)
//   m:save_bvh(path [, {decimals=6}])
//   m:contacts() -> { {foot="left"|"right", first=, last= (1-based frames), start=, stop= (s),
//                      x=, y=, z=, yaw= (radians)}, ... }
#include "duet/bvh.h"
#include "contacts.h"
#include "procedural_steps.h"

#include "wrap_stepspace.h"

#include "duet/luax.h"

namespace duet::stepspace {

namespace {

const std::shared_ptr<Motion>& self(lua_State* L) { return lua::check_object<Motion>(L, 1); }



int w_Motion_frames(lua_State* L) {
    return lua::guard(L, [&] { lua_pushinteger(L, self(L)->frames()); return 1; });
}
int w_Motion_fps(lua_State* L) {
    return lua::guard(L, [&] { lua_pushnumber(L, self(L)->fps()); return 1; });
}
int w_Motion_frame_time(lua_State* L) {
    return lua::guard(L, [&] { lua_pushnumber(L, self(L)->frame_time); return 1; });
}
int w_Motion_duration(lua_State* L) {
    return lua::guard(L, [&] { lua_pushnumber(L, self(L)->duration()); return 1; });
}
int w_Motion_tpose_first_frame(lua_State* L) {
    return lua::guard(L, [&] { lua_pushboolean(L, self(L)->tpose_first_frame); return 1; });
}
int w_Motion_joints(lua_State* L) {
    return lua::guard(L, [&] {
        const Skeleton& s = self(L)->skeleton;
        lua_createtable(L, s.size(), 0);
        for (int j = 0; j < s.size(); ++j) {
            lua_pushstring(L, s.joints[size_t(j)].name.c_str());
            lua_rawseti(L, -2, j + 1);
        }
        return 1;
    });
}

int w_Motion_pose(lua_State* L) {
    return lua::guard(L, [&] {
        const Motion& m = *self(L);
        const WorldPose w = m.world_pose(lua::check_number(L, 2));
        lua_createtable(L, 0, m.joints());
        for (int j = 0; j < m.joints(); ++j) {
            lua_createtable(L, 0, 7);
            const glm::dvec3& p = w.positions[size_t(j)];
            const glm::dquat& q = w.orientations[size_t(j)];
            lua::set_field(L, "x", p.x), lua::set_field(L, "y", p.y), lua::set_field(L, "z", p.z);
            lua::set_field(L, "qw", q.w), lua::set_field(L, "qx", q.x), lua::set_field(L, "qy", q.y), lua::set_field(L, "qz", q.z);
            lua_setfield(L, -2, m.skeleton.joints[size_t(j)].name.c_str());
        }
        return 1;
    });
}

int w_Motion_save_bvh(lua_State* L) {
    return lua::guard(L, [&] {
        const Motion& m = *self(L);
        std::string path = lua::check_string(L, 2);
        int decimals = 6;
        if (!lua_isnoneornil(L, 3)) {
            lua::Options opt(L, 3, "Motion:save_bvh", {"decimals"});
            decimals = int(opt.integer("decimals", 6));
            if (decimals < 0 || decimals > 9) opt.fail("decimals", "an integer from 0 to 9");
        }
        write_bvh(path, m, decimals);
        return 0;
    });
}

int w_Motion_contacts(lua_State* L) {
    return lua::guard(L, [&] {
        const Motion& m = *self(L);
        ContactResult r = detect_contacts(m);
        lua_createtable(L, int(r.contacts.size()), 0);
        for (size_t i = 0; i < r.contacts.size(); ++i) {
            const Contact& c = r.contacts[i];
            lua_createtable(L, 0, 9);
            lua::set_fields(L, {{"foot", foot_name(c.foot)}, {"first", c.first + 1}, {"last", c.last + 1},
                                {"start", c.first * m.frame_time}, {"stop", c.last * m.frame_time}, {"x", c.position.x},
                                {"y", c.position.y}, {"z", c.position.z}, {"yaw", c.yaw}});
            lua_rawseti(L, -2, lua_Integer(i + 1));
        }
        return 1;
    });
}

} // namespace

int w_load_bvh(lua_State* L) {
    return lua::guard(L, [&] {
        std::string path = lua::check_string(L, 1);
        BvhOptions o;
        if (!lua_isnoneornil(L, 2)) {
            lua::Options opt(L, 2, "stepspace.load_bvh", {"scale", "drop_tpose"});
            o.scale = opt.number("scale", 1.0);
            o.drop_tpose = opt.boolean("drop_tpose", false);
        }
        lua::push_object(L, std::make_shared<Motion>(read_bvh(path, o)));
        return 1;
    });
}

int w_procedural_clips(lua_State* L) {
    return lua::guard(L, [&] {
        std::vector<ProceduralClip> clips = make_builtin_clips();
        lua_createtable(L, int(clips.size()), 0);
        for (size_t i = 0; i < clips.size(); ++i) {
            lua_createtable(L, 0, 2);
            lua::set_field(L, "name", clips[i].name);
            lua::push_object(L, std::make_shared<Motion>(std::move(clips[i].motion)));
            lua_setfield(L, -2, "motion");
            lua_rawseti(L, -2, lua_Integer(i + 1));
        }
        return 1;
    });
}

void define_motion_class(lua_State* L) {
    static const luaL_Reg methods[] = {{"frames", w_Motion_frames}, {"fps", w_Motion_fps}, {"frame_time", w_Motion_frame_time},
                                       {"duration", w_Motion_duration}, {"joints", w_Motion_joints},
                                       {"tpose_first_frame", w_Motion_tpose_first_frame}, {"pose", w_Motion_pose},
                                       {"save_bvh", w_Motion_save_bvh}, {"contacts", w_Motion_contacts}, {nullptr, nullptr}};
    lua::define_class<Motion>(L, methods);
}

} // namespace duet::stepspace
