// Tab completion for the REPL: globals, table fields and methods of the live Lua state.
#pragma once

#include <string>
#include <vector>

struct lua_State;

namespace duet::app {

// The completions of `expression`, a run of names joined by '.' and ':' that ends where the
// cursor is ("string.fo", "song:ti", "pri"): each is the whole expression completed
// ("string.format", "song:time_at_beat("), sorted. Methods (after ':') end in "(", since
// they can only be called; fields stay bare, since a function field may be passed as a value.
// Looking things up never runs Lua code: tables are read raw, through __index tables (or the
// methods table an __index function keeps as its first upvalue) only.
std::vector<std::string> completions(lua_State* L, const std::string& expression);

// Installs completions() as libedit's completion hook for the REPL on `L`.
void install_completion(lua_State* L);

} // namespace duet::app
