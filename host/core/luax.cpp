// Lua binding helpers (duet/luax.h).
#include "duet/luax.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace duet::lua {

// The calling function's name the way luaL_argerror finds it, for messages.
static std::string function_name(lua_State* L, int* arg) {
    lua_Debug ar;
    if (!lua_getstack(L, 0, &ar)) return "?";
    lua_getinfo(L, "n", &ar);
    if (ar.namewhat && std::strcmp(ar.namewhat, "method") == 0) {
        --*arg;  // do not count `self`
        if (*arg == 0) return std::string("calling '") + (ar.name ? ar.name : "?") + "' on bad self";
    }
    return ar.name ? ar.name : "?";
}

void arg_error(lua_State* L, int arg, std::string_view message) {
    int shown = arg;
    std::string fname = function_name(L, &shown);
    if (fname.rfind("calling '", 0) == 0) throw ArgError(fname + " (" + std::string(message) + ")");
    throw ArgError("bad argument #" + std::to_string(shown) + " to '" + fname + "' (" + std::string(message) + ")");
}

void type_error(lua_State* L, int arg, std::string_view tname) {
    std::string got = luaL_typename(L, arg);
    int t = luaL_getmetafield(L, arg, "__name");  // pushes nothing when absent
    if (t == LUA_TSTRING) got = lua_tostring(L, -1);
    if (t != LUA_TNIL) lua_pop(L, 1);
    arg_error(L, arg, std::string(tname) + " expected, got " + got);
}

std::string check_string(lua_State* L, int arg) {
    if (lua_type(L, arg) != LUA_TSTRING) type_error(L, arg, "string");
    size_t n = 0;
    const char* s = lua_tolstring(L, arg, &n);
    return std::string(s, n);
}

double check_number(lua_State* L, int arg) {
    int ok = 0;
    double v = lua_tonumberx(L, arg, &ok);
    if (!ok || lua_type(L, arg) != LUA_TNUMBER) type_error(L, arg, "number");
    if (!std::isfinite(v)) arg_error(L, arg, "finite number expected");
    return v;
}

long long check_integer(lua_State* L, int arg) {
    int ok = 0;
    lua_Integer v = lua_tointegerx(L, arg, &ok);
    if (!ok) {
        if (lua_type(L, arg) == LUA_TNUMBER) arg_error(L, arg, "number has no integer representation");
        type_error(L, arg, "integer");
    }
    return v;
}

bool check_boolean(lua_State* L, int arg) {
    if (lua_type(L, arg) != LUA_TBOOLEAN) type_error(L, arg, "boolean");
    return lua_toboolean(L, arg);
}

void check_table(lua_State* L, int arg) {
    if (lua_type(L, arg) != LUA_TTABLE) type_error(L, arg, "table");
}

std::string opt_string(lua_State* L, int arg, std::string_view def) {
    return lua_isnoneornil(L, arg) ? std::string(def) : check_string(L, arg);
}
double opt_number(lua_State* L, int arg, double def) {
    return lua_isnoneornil(L, arg) ? def : check_number(L, arg);
}
long long opt_integer(lua_State* L, int arg, long long def) {
    return lua_isnoneornil(L, arg) ? def : check_integer(L, arg);
}

// ---- classes ---------------------------------------------------------------------------

namespace detail {

int tostring(lua_State* L) {
    const char* name = "object";
    if (luaL_getmetafield(L, 1, "__name") == LUA_TSTRING) name = lua_tostring(L, -1);
    lua_pushfstring(L, "%s: %p", name, lua_topointer(L, 1));
    return 1;
}

void define_metatable(lua_State* L, const char* name, const luaL_Reg* methods, const luaL_Reg* metamethods, lua_CFunction gc) {
    luaL_newmetatable(L, name);  // sets __name; returns the existing table if there is one
    lua_getfield(L, -1, "__index");
    if (!lua_istable(L, -1)) {
        lua_pop(L, 1);
        lua_newtable(L);
        lua_pushvalue(L, -1);
        lua_setfield(L, -3, "__index");
    }
    if (methods) luaL_setfuncs(L, methods, 0);
    lua_pop(L, 1);
    lua_pushcfunction(L, gc);
    lua_setfield(L, -2, "__gc");
    if (metamethods) luaL_setfuncs(L, metamethods, 0);
    if (lua_getfield(L, -1, "__tostring") == LUA_TNIL) {
        lua_pop(L, 1);
        lua_pushcfunction(L, tostring);
        lua_setfield(L, -2, "__tostring");
    } else {
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
}

void object_error(lua_State* L, int arg, const char* name) { type_error(L, arg, name); }

} // namespace detail

// ---- option tables ---------------------------------------------------------------------

Options::Options(lua_State* L, int arg, std::string fname, std::initializer_list<const char*> known)
    : L_(L), arg_(lua_absindex(L, arg)), fname_(std::move(fname)) {
    if (lua_type(L, arg_) != LUA_TTABLE) {
        std::string got = luaL_typename(L, arg_);
        throw ArgError(fname_ + ": options table expected, got " + got);
    }
    std::vector<std::string> names(known.begin(), known.end());
    lua_pushnil(L);
    while (lua_next(L, arg_) != 0) {
        lua_pop(L, 1);
        if (lua_type(L, -1) != LUA_TSTRING) {
            lua_pop(L, 1);
            throw ArgError(fname_ + ": option names must be strings");
        }
        std::string key = lua_tostring(L, -1);
        if (std::find(names.begin(), names.end(), key) == names.end()) {
            lua_pop(L, 1);
            std::string list;
            for (auto& n : names) list += (list.empty() ? "" : ", ") + n;
            std::string hint = closest_name(key, names);
            throw ArgError(fname_ + ": unknown option '" + key + "'" +
                           (hint.empty() ? "" : " (did you mean '" + hint + "'?)") + "; expected one of: " + list);
        }
    }
}

int Options::push(const char* key) const { return lua_getfield(L_, arg_, key); }

bool Options::has(const char* key) const {
    bool present = push(key) != LUA_TNIL;
    lua_pop(L_, 1);
    return present;
}

void Options::fail(const char* key, std::string_view expected) const {
    push(key);
    std::string got = luaL_typename(L_, -1);
    if (lua_type(L_, -1) == LUA_TNUMBER || lua_type(L_, -1) == LUA_TSTRING) got += " " + std::string(lua_tostring(L_, -1));
    if (luaL_getmetafield(L_, -1, "__name") != LUA_TNIL) {  // an object: name its class ("got duet.Moves")
        if (lua_type(L_, -1) == LUA_TSTRING) got = lua_tostring(L_, -1);
        lua_pop(L_, 1);
    }
    lua_pop(L_, 1);
    throw ArgError(fname_ + ": option '" + key + "': " + std::string(expected) + " expected, got " + got);
}

void Options::require(const char* key) const {
    if (!has(key)) throw ArgError(fname_ + ": option '" + key + "' is required");
}

double Options::number(const char* key, double def) const {
    int t = push(key);
    if (t == LUA_TNIL) {
        lua_pop(L_, 1);
        return def;
    }
    double v = lua_tonumber(L_, -1);
    lua_pop(L_, 1);
    if (t != LUA_TNUMBER || !std::isfinite(v)) fail(key, "number");
    return v;
}

long long Options::integer(const char* key, long long def) const {
    int t = push(key);
    if (t == LUA_TNIL) {
        lua_pop(L_, 1);
        return def;
    }
    int ok = 0;
    lua_Integer v = lua_tointegerx(L_, -1, &ok);
    lua_pop(L_, 1);
    if (t != LUA_TNUMBER || !ok) fail(key, "integer");
    return v;
}

bool Options::boolean(const char* key, bool def) const {
    int t = push(key);
    bool v = lua_toboolean(L_, -1);
    lua_pop(L_, 1);
    if (t == LUA_TNIL) return def;
    if (t != LUA_TBOOLEAN) fail(key, "boolean");
    return v;
}

std::string Options::string(const char* key, std::string_view def) const {
    int t = push(key);
    if (t == LUA_TNIL) {
        lua_pop(L_, 1);
        return std::string(def);
    }
    if (t != LUA_TSTRING) {
        lua_pop(L_, 1);
        fail(key, "string");
    }
    size_t n = 0;
    const char* s = lua_tolstring(L_, -1, &n);
    std::string v(s, n);
    lua_pop(L_, 1);
    return v;
}

std::string Options::choice(const char* key, std::string_view def, std::initializer_list<const char*> choices) const {
    std::string v = string(key, def);
    std::string list;
    for (const char* c : choices) {
        if (v == c) return v;
        list += (list.empty() ? "" : ", ") + std::string(c);
    }
    throw ArgError(fname_ + ": option '" + key + "': '" + v + "' is not one of: " + list);
}

void set_field(lua_State* L, const char* key, double value) {
    lua_pushnumber(L, value);
    lua_setfield(L, -2, key);
}
void set_field(lua_State* L, const char* key, long long value) {
    lua_pushinteger(L, value);
    lua_setfield(L, -2, key);
}
void set_field(lua_State* L, const char* key, int value) { set_field(L, key, (long long)value); }
void set_field(lua_State* L, const char* key, const std::string& value) {
    lua_pushlstring(L, value.data(), value.size());
    lua_setfield(L, -2, key);
}
void set_field(lua_State* L, const char* key, const char* value) {
    lua_pushstring(L, value);
    lua_setfield(L, -2, key);
}
void set_field_bool(lua_State* L, const char* key, bool value) {
    lua_pushboolean(L, value);
    lua_setfield(L, -2, key);
}

void set_field_measured(lua_State* L, const char* key, double value) {
    if (std::isfinite(value)) set_field(L, key, value);
}

void Field::set(lua_State* L) const {
    switch (kind_) {
    case Integer: lua_pushinteger(L, integer_); break;
    case Number: lua_pushnumber(L, number_); break;
    case MeasuredNumber:
        if (!std::isfinite(number_)) return;
        lua_pushnumber(L, number_);
        break;
    case String: lua_pushlstring(L, string_.data(), string_.size()); break;
    case Bool: lua_pushboolean(L, integer_ != 0); break;
    }
    lua_setfield(L, -2, key_);
}

void push_strings(lua_State* L, const std::vector<std::string>& strings) {
    push_list(L, strings, [L](const std::string& s) { lua_pushlstring(L, s.data(), s.size()); });
}

void set_fields(lua_State* L, std::initializer_list<Field> fields) {
    for (const Field& f : fields) f.set(L);
}

void push_fields(lua_State* L, std::initializer_list<Field> fields) {
    lua_createtable(L, 0, int(fields.size()));
    set_fields(L, fields);
}

void new_module(lua_State* L, const luaL_Reg* functions) {
    lua_newtable(L);
    luaL_setfuncs(L, functions, 0);
}

} // namespace duet::lua
