// The interactive loop of the duet executable (after lua.c's doREPL).
#pragma once

struct lua_State;

namespace duet::app {

// Reads lines until end of input, running each as Lua; returns the exit status (0).
int repl(lua_State* L);

} // namespace duet::app
