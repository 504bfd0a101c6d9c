// duet/lua_host.h: the Lua side of the host — the state, `require` of plug-ins, running chunks.
//
// After lua.c: chunks run under a message handler that adds a traceback, and the caller
// reports the message. The state has the standard libraries, package.path extended with the
// installed lua/ folder, a searcher that finds plug-in modules, and the global `duet` table
// (version, plugins(), log(level, message), write_file, make_dirs, now, path_kind, closest_name).
#pragma once

#include <string>

struct lua_State;

namespace duet {

class Host;

// A new state wired to `host` (Host's constructor calls this).
lua_State* open_lua_state(Host& host);

// Calls the function below `nargs` arguments on the stack, with a traceback handler.
int call_with_traceback(lua_State* L, int nargs, int nresults);
// Prints the error message at the top of the stack (if any) to stderr and pops it.
int report(lua_State* L, int status);

// How a loaded chunk is called: call_with_traceback, or one that also handles Ctrl-C (duet's
// executable passes its call_interruptible, so that a running script stops with "interrupted!").
using ChunkCall = int (*)(lua_State* L, int nargs, int nresults);

// Loads and runs a file ("-" or empty: standard input), passing the values in `arg` as `...`.
int run_file(lua_State* L, const std::string& path, ChunkCall call = call_with_traceback);
// Loads and runs a string as a chunk named `name`.
int run_string(lua_State* L, const std::string& code, const std::string& name, ChunkCall call = call_with_traceback);

} // namespace duet
