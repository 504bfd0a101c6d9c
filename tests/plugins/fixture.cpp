// One source, many fixture plug-ins: each build of it defines a different kind of plug-in
// (good, or broken in exactly one way) for the loader tests. FIXTURE picks which.
#include <duet/luax.h>
#include <duet/plugin.h>

#include <cstring>

namespace {
#pragma GCC diagnostic ignored "-Wunused-function"

int greet(lua_State* L) {
    return duet::lua::guard(L, [&] {
        std::string who = duet::lua::opt_string(L, 1, "world");
        lua_pushstring(L, ("hello, " + who).c_str());
        return 1;
    });
}

int open_module(lua_State* L) {
    static const luaL_Reg functions[] = {{"greet", greet}, {nullptr, nullptr}};
    duet::lua::new_module(L, functions);
    return 1;
}

int init_fails(const duet_host*, char* error, size_t size) {
    std::strncpy(error, "the fixture refuses to start", size);
    return 1;
}

const duet_log_v1* logger = nullptr;
int init_ok(const duet_host* host, char*, size_t) {
    logger = static_cast<const duet_log_v1*>(host->get_service(host, "duet.log/1"));
    return logger ? 0 : 1;
}

} // namespace

#define STR2(x) #x
#define STR(x) STR2(x)

#if FIXTURE_GOOD
DUET_PLUGIN("test." STR(FIXTURE_NAME), "1.2.3", "A good fixture plug-in", STR(FIXTURE_NAME), nullptr, init_ok, nullptr,
            open_module);
#elif FIXTURE_NO_ENTRY
extern "C" {
__attribute__((visibility("default"))) int not_the_entry = 1;
}
#elif FIXTURE_ABI_MAJOR
extern "C" __attribute__((visibility("default"))) const duet_plugin duet_plugin_entry = {
    2, 0, sizeof(duet_plugin), "test.abi_major", "1", "built for ABI 2.0", "abi_major", nullptr, nullptr, nullptr,
    open_module};
#elif FIXTURE_ABI_MINOR
extern "C" __attribute__((visibility("default"))) const duet_plugin duet_plugin_entry = {
    1, 9, sizeof(duet_plugin), "test.abi_minor", "1", "built for ABI 1.9", "abi_minor", nullptr, nullptr, nullptr,
    open_module};
#elif FIXTURE_STRUCT_SIZE
extern "C" __attribute__((visibility("default"))) const duet_plugin duet_plugin_entry = {
    1, 0, sizeof(duet_plugin) - 8, "test.struct_size", "1", "wrong size", "struct_size", nullptr, nullptr, nullptr,
    open_module};
#elif FIXTURE_INIT_FAILS
DUET_PLUGIN("test.init_fails", "1", "init fails", "init_fails", nullptr, init_fails, nullptr, open_module);
#elif FIXTURE_DUPLICATE
DUET_PLUGIN("test.good", "9.9.9", "same id as good", "duplicate", nullptr, nullptr, nullptr, open_module);
#endif
