// Ctrl-C while a chunk runs: "interrupted!" raised inside it, as lua.c does (laction/lstop).
#pragma once

struct lua_State;

namespace duet::app {

// duet::call_with_traceback (duet/lua_host.h) with SIGINT turned into a Lua error
// "interrupted!" at the next Lua instruction, call or return, or at the next step of a C++ loop
// that polls duet/interrupt.h. A second Ctrl-C before either ends the program, as it would
// without this.
int call_interruptible(lua_State* L, int nargs, int nresults);

} // namespace duet::app
