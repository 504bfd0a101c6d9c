// After lua.c (Lua 5.4's laction, lstop and docall): a signal handler may not touch the Lua
// state beyond lua_sethook, which Lua's ldebug.c says may be called during a signal; the hook
// then runs inside the interpreter at a safe point and raises the error there.
#include "interrupt.h"

#include <lua.hpp>

#include <csignal>

#include "duet/interrupt.h"
#include "duet/lua_host.h"

namespace duet::app {
namespace {

lua_State* running = nullptr;  // the state whose chunk a Ctrl-C interrupts

// The hook: raises the error unless a C++ loop already did for this Ctrl-C.
void stop(lua_State* L, lua_Debug*) {
    lua_sethook(L, nullptr, 0, 0);
    if (take_interrupt()) luaL_error(L, "interrupted!");
}

void on_sigint(int signal) {
    std::signal(signal, SIG_DFL);  // if neither is ever reached, a second Ctrl-C ends duet
    request_interrupt();           // for C++ loops that poll it (duet/interrupt.h)
    lua_sethook(running, stop, LUA_MASKCALL | LUA_MASKRET | LUA_MASKLINE | LUA_MASKCOUNT, 1);
}

} // namespace

int call_interruptible(lua_State* L, int nargs, int nresults) {
    running = L;
    clear_interrupt();
    auto previous = std::signal(SIGINT, on_sigint);
    int status = call_with_traceback(L, nargs, nresults);
    std::signal(SIGINT, previous);
    lua_sethook(L, nullptr, 0, 0);  // a Ctrl-C that came after the chunk's last instruction
    clear_interrupt();
    return status;
}

} // namespace duet::app
