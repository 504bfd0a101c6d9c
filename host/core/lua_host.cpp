// The Lua state of the host: libraries, paths, the plug-in searcher, the `duet` table.
#include "duet/lua_host.h"

#include <lua.hpp>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "duet/error.h"
#include "duet/files.h"
#include "duet/host.h"
#include "duet/luax.h"

namespace duet {
namespace {

const char* const HOST_KEY = "duet.host";

Host& host_of(lua_State* L) {
    lua_getfield(L, LUA_REGISTRYINDEX, HOST_KEY);
    auto* host = static_cast<Host*>(lua_touserdata(L, -1));
    lua_pop(L, 1);
    return *host;
}

int message_handler(lua_State* L) {
    const char* msg = lua_tostring(L, 1);
    if (!msg) {
        if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) return 1;
        msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
    }
    luaL_traceback(L, L, msg, 1);
    return 1;
}

// Calls the plug-in's open_lua with the module name, as require does for a luaopen_ function.
int open_plugin_module(lua_State* L) {
    auto* record = static_cast<PluginRecord*>(lua_touserdata(L, lua_upvalueindex(1)));
    if (!record->entry || !record->entry->open_lua)
        return luaL_error(L, "plug-in %s has no Lua module", record->file.c_str());
    lua_settop(L, 0);
    return record->entry->open_lua(L);
}

// package.searchers entry: finds the plug-in providing the module and initializes it.
// Pushes its results and returns how many, or -1 after pushing an error message; it holds
// C++ strings, so the caller raises the error once they are gone (lua_error longjmps).
int search_plugin(lua_State* L, const char* name) {
    Host& host = host_of(L);
    PluginRecord* record = host.find_module(name);
    if (!record) {
        lua_pushfstring(L, "no duet plug-in provides '%s'", name);
        return 1;
    }
    if (!host.init(*record)) {
        std::string message = std::string("module '") + name + "': plug-in " + record->error;
        lua_pushlstring(L, message.data(), message.size());
        return -1;
    }
    if (!record->entry->open_lua) {
        lua_pushfstring(L, "plug-in %s has no Lua module", record->file.c_str());
        return 1;
    }
    lua_pushlightuserdata(L, record);
    lua_pushcclosure(L, open_plugin_module, 1);
    lua_pushstring(L, record->file.c_str());
    return 2;
}

int plugin_searcher(lua_State* L) {
    const char* name = luaL_checkstring(L, 1);
    int results = search_plugin(L, name);
    return results < 0 ? lua_error(L) : results;
}

// duet.plugins(): loads every plug-in; returns a list of {id, version, file, description, module, status, error}.
int duet_plugins(lua_State* L) {
    Host& host = host_of(L);
    const auto& records = host.load_all();
    lua_createtable(L, int(records.size()), 0);
    int i = 0;
    for (const auto& r : records) {
        lua_createtable(L, 0, 7);
        lua::set_fields(L, {{"id", r.id}, {"version", r.version}, {"file", r.file}, {"description", r.description},
                            {"module", r.lua_module}, {"status", to_string(r.status)}});
        if (!r.error.empty()) lua::set_field(L, "error", r.error);
        lua_rawseti(L, -2, ++i);
    }
    return 1;
}

// duet.log(level, message): level is "debug", "info", "warn" or "error".
int duet_log(lua_State* L) {
    static const char* const levels[] = {"debug", "info", "warn", "error", nullptr};
    int level = luaL_checkoption(L, 1, nullptr, levels);
    size_t n = 0;
    const char* message = luaL_tolstring(L, 2, &n);
    lua_Debug ar;
    std::string source = "lua";
    if (lua_getstack(L, 1, &ar) && lua_getinfo(L, "Sl", &ar) && ar.currentline > 0)
        source = std::string(ar.short_src) + ":" + std::to_string(ar.currentline);
    host_of(L).log(level, source, std::string_view(message, n));
    return 0;
}

// duet.write_file(path, text): writes atomically (temp file + rename); refuses to overwrite an
// input of this run.
int duet_write_file(lua_State* L) {
    return lua::guard(L, [&] {
        std::string path = lua::check_string(L, 1);
        std::string text = lua::check_string(L, 2);
        write_file_atomic(path, text);
        return 0;
    });
}

// duet.make_dirs(path): creates a folder and its parents (nothing if it exists).
int duet_make_dirs(lua_State* L) {
    return lua::guard(L, [&] {
        std::string path = lua::check_string(L, 1);
        std::error_code ec;
        std::filesystem::create_directories(path, ec);
        if (ec) throw Error(path + ": cannot create the folder: " + ec.message());
        return 0;
    });
}

// duet.now(): seconds on a monotonic clock, for timing stages and estimating what is left.
int duet_now(lua_State* L) {
    auto t = std::chrono::steady_clock::now().time_since_epoch();
    lua_pushnumber(L, std::chrono::duration<double>(t).count());
    return 1;
}

// duet.path_kind(path): "directory", "file", "other" or nil (nothing there), and whether this
// process may write there (access(2) W_OK). Scripts check their output folders with it before any
// work (lua/duet/pipeline.lua check_inputs), so that a bad --out costs nothing.
int duet_path_kind(lua_State* L) {
    return lua::guard(L, [&] {
        std::string path = lua::check_string(L, 1);
        std::error_code ec;
        auto status = std::filesystem::status(path, ec);
        if (ec || !std::filesystem::exists(status)) {
            lua_pushnil(L);
            return 1;
        }
        lua_pushstring(L, std::filesystem::is_directory(status) ? "directory"
                          : std::filesystem::is_regular_file(status) ? "file"
                                                                     : "other");
        lua_pushboolean(L, access(path.c_str(), W_OK) == 0);
        return 2;
    });
}

// duet.closest_name(name, {known...}): the known name closest to `name` (duet::closest_name in
// host/core/error.cpp, which the plug-ins' option tables use too), or nil when none is plausible.
int duet_closest_name(lua_State* L) {
    return lua::guard(L, [&] {
        std::string name = lua::check_string(L, 1);
        lua::check_table(L, 2);
        std::vector<std::string> known;
        for (lua_Integer i = 1, n = lua_Integer(lua_rawlen(L, 2)); i <= n; ++i) {
            if (lua_rawgeti(L, 2, i) == LUA_TSTRING) known.emplace_back(lua_tostring(L, -1));
            lua_pop(L, 1);
        }
        std::string best = closest_name(name, known);
        if (best.empty()) lua_pushnil(L);
        else lua_pushlstring(L, best.data(), best.size());
        return 1;
    });
}

void extend_package_path(lua_State* L) {
    std::string lua_dir = Host::share_dir() + "/lua";
    lua_getglobal(L, "package");
    lua_getfield(L, -1, "path");
    std::string path = lua_tostring(L, -1);
    lua_pop(L, 1);
    path = lua_dir + "/?.lua;" + lua_dir + "/?/init.lua;" + path;
    lua_pushlstring(L, path.data(), path.size());
    lua_setfield(L, -2, "path");
    // The plug-in searcher goes after the preload and Lua-file searchers, so that a pure-Lua
    // module (require "duet.options") never makes the host look through the plug-in folders.
    lua_getfield(L, -1, "searchers");
    lua_Integer n = luaL_len(L, -1);
    for (lua_Integer i = n; i >= 3; --i) {
        lua_rawgeti(L, -1, i);
        lua_rawseti(L, -2, i + 1);
    }
    lua_pushcfunction(L, plugin_searcher);
    lua_rawseti(L, -2, 3);
    lua_pop(L, 2);
}

} // namespace

lua_State* open_lua_state(Host& host) {
    lua_State* L = luaL_newstate();
    if (!L) return nullptr;
    luaL_openlibs(L);
    lua_pushlightuserdata(L, &host);
    lua_setfield(L, LUA_REGISTRYINDEX, HOST_KEY);
    extend_package_path(L);
    static const luaL_Reg functions[] = {{"plugins", duet_plugins},     {"log", duet_log},
                                         {"write_file", duet_write_file}, {"make_dirs", duet_make_dirs},
                                         {"now", duet_now},               {"path_kind", duet_path_kind},
                                         {"closest_name", duet_closest_name}, {nullptr, nullptr}};
    luaL_newlib(L, functions);
#ifdef DUET_VERSION
    lua_pushstring(L, DUET_VERSION);
#else
    lua_pushstring(L, "0");
#endif
    lua_setfield(L, -2, "version");
    lua_pushstring(L, Host::share_dir().c_str());
    lua_setfield(L, -2, "share_dir");
    lua_setglobal(L, "duet");
    return L;
}

int call_with_traceback(lua_State* L, int nargs, int nresults) {
    int base = lua_gettop(L) - nargs;
    lua_pushcfunction(L, message_handler);
    lua_insert(L, base);
    int status = lua_pcall(L, nargs, nresults, base);
    lua_remove(L, base);
    return status;
}

int report(lua_State* L, int status) {
    if (status != LUA_OK && lua_gettop(L) > 0) {
        const char* msg = lua_tostring(L, -1);
        std::fprintf(stderr, "duet: %s\n", msg ? msg : "(error object is not a string)");
        std::fflush(stderr);
        lua_pop(L, 1);
    }
    return status;
}

// Pushes the script arguments arg[1..n] (as lua.c does) and returns how many.
static int push_script_args(lua_State* L) {
    if (lua_getglobal(L, "arg") != LUA_TTABLE) {
        lua_pop(L, 1);
        return 0;
    }
    int n = int(luaL_len(L, -1));
    luaL_checkstack(L, n + 3, "too many arguments to script");
    for (int i = 1; i <= n; ++i) lua_rawgeti(L, -i, i);
    lua_remove(L, -n - 1);
    return n;
}

int run_file(lua_State* L, const std::string& path, ChunkCall call) {
    const char* fname = (path.empty() || path == "-") ? nullptr : path.c_str();
    int status = luaL_loadfile(L, fname);
    if (status == LUA_OK) {
        int n = push_script_args(L);
        status = call(L, n, 0);
    }
    return report(L, status);
}

int run_string(lua_State* L, const std::string& code, const std::string& name, ChunkCall call) {
    int status = luaL_loadbuffer(L, code.data(), code.size(), name.c_str());
    if (status == LUA_OK) status = call(L, 0, 0);
    return report(L, status);
}

} // namespace duet
