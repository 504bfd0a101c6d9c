// wrap_danceplan.h: the danceplan plug-in's Lua bindings: module functions w_<name>, class
// methods w_<Class>_<method> in the wrap_<Class>.cpp files.
#pragma once

#include <lua.hpp>

#include <memory>
#include <vector>

#include "duet/danceplan.h"
#include "generate.h"
#include "moves.h"
#include "problem.h"
#include "rules.h"

#include "duet/lua_classes.h"

// The plug-in's own Lua classes (duet/luax.h's class_name<T>).
namespace duet::lua {
template <> inline constexpr const char* class_name<danceplan::Rules> = "duet.Rules";
template <> inline constexpr const char* class_name<danceplan::MoveSet> = "duet.Moves";
} // namespace duet::lua

namespace duet::danceplan {


int open_module(lua_State* L);  // require "danceplan"

void define_rules_class(lua_State* L);
void define_moves_class(lua_State* L);
void define_plan_class(lua_State* L);

int w_load_rules(lua_State* L);   // danceplan.load_rules(path)
int w_load_moves(lua_State* L);   // danceplan.load_moves(path)
int w_load(lua_State* L);         // danceplan.load(path): a plan file
int w_parse_rules(lua_State* L);  // danceplan.parse_rules(xml [, name])
int w_parse_moves(lua_State* L);  // danceplan.parse_moves(xml [, name])
int w_parse(lua_State* L);        // danceplan.parse(xml [, name]): a plan from a string
int w_generate(lua_State* L);     // danceplan.generate{song, rules, moves, seed, first, combination_chance, parts}
int w_lint(lua_State* L);         // danceplan.lint(rules, moves [, first])

// Pushes a list of {severity = "error"|"warning", message = ...}.
void push_problems(lua_State* L, const std::vector<Problem>& problems);

// What generate and regenerate_from read from their options table.
struct GenerateInput {
    std::shared_ptr<const Song> song;
    std::shared_ptr<const Rules> rules;
    std::shared_ptr<const MoveSet> moves;
    GenerateOptions options;
};
GenerateInput read_generate_input(lua_State* L, const lua::Options& o);

// Pushes a plan as a duet.DancePlan and logs its warnings.
void push_plan(lua_State* L, std::shared_ptr<DancePlan> plan);

} // namespace duet::danceplan
