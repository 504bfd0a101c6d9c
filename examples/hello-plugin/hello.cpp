// hello: the smallest complete duet plug-in. `require "hello"` loads it.
#include <duet/luax.h>
#include <duet/plugin.h>

#include <cstdio>
#include <string>

namespace {

const duet_log_v1* logger = nullptr;  // a host service, looked up in init

// hello.greet([name]) -> "hello, name"
int greet(lua_State* L) {
    return duet::lua::guard(L, [&] {  // C++ exceptions become Lua errors here
        std::string name = duet::lua::opt_string(L, 1, "world");
        lua_pushstring(L, ("hello, " + name).c_str());
        return 1;
    });
}

int init(const duet_host* host, char* error, size_t error_size) {
    logger = static_cast<const duet_log_v1*>(host->get_service(host, "duet.log/1"));
    if (!logger) {
        snprintf(error, error_size, "the host has no duet.log/1 service");
        return 1;
    }
    logger->log(DUET_LOG_DEBUG, "hello", "hello plug-in ready");
    return 0;
}

int open_hello(lua_State* L) {
    static const luaL_Reg functions[] = {{"greet", greet}, {nullptr, nullptr}};
    duet::lua::new_module(L, functions);
    return 1;
}

} // namespace

// id, version, description, Lua module, services it publishes, init, deinit, module opener
DUET_PLUGIN("example.hello", "1.0.0", "Says hello (the README's example plug-in)", "hello", nullptr, init, nullptr,
            open_hello);
