// wrap_stepspace.h: the stepspace plug-in's Lua bindings, as wrap_stepspace.cpp registers them.
// Module functions are w_<name>; each class file (wrap_Motion.cpp, wrap_StepDatabase.cpp,
// wrap_Footplan.cpp) defines its class's methods (w_<Class>_<method>) and a define_*_class.
#pragma once

#include "step_database.h"

#include "duet/lua_classes.h"

#include <lua.hpp>

// The plug-in's own Lua class (duet/luax.h's class_name<T>).
namespace duet::lua {
template <> inline constexpr const char* class_name<stepspace::StepDatabase> = "duet.StepDatabase";
} // namespace duet::lua

namespace duet::stepspace {

int open_module(lua_State* L);  // require "stepspace"

void define_motion_class(lua_State* L);    // duet.Motion
void define_database_class(lua_State* L);  // duet.StepDatabase
void define_footplan_class(lua_State* L);  // duet.Footplan

int w_load_bvh(lua_State* L);          // stepspace.load_bvh(path [, {scale, drop_tpose}])
int w_procedural_clips(lua_State* L);  // stepspace.procedural_clips()
int w_database(lua_State* L);          // stepspace.database([paths])
int w_load_database(lua_State* L);     // stepspace.load_database(path)
int w_footplans(lua_State* L);         // stepspace.footplans(plan, song [, options])
int w_load_footplan(lua_State* L);     // stepspace.load_footplan(path)
int w_synthesize(lua_State* L);        // stepspace.synthesize(footplan, db [, options])
int w_evaluate(lua_State* L);          // stepspace.evaluate{leader, partner, footplans, song}
int w_naturalness(lua_State* L);       // stepspace.naturalness{leader, partner, reference}

} // namespace duet::stepspace
