// duet/luax.h: the helpers every Lua binding uses (after LÖVE's runtime.h and liolib.c).
//
// Rules they enforce:
//  - C++ exceptions never cross into Lua: a binding's body runs inside duet::lua::guard(),
//    which catches and raises a Lua error after the try block has unwound.
//  - Argument checks inside a guarded body throw (check_* below) instead of longjmp-ing over
//    C++ destructors; their messages read like luaL_argerror's.
//  - Classes are named metatables ("duet.Song") holding a std::shared_ptr<T>, with methods on
//    __index, __gc and __tostring. Any plug-in can check an object another plug-in pushed,
//    because the types live in libduet.
//  - Options come as tables; an unknown key is an error that lists the valid ones.
#pragma once

#include <lua.hpp>

#include <initializer_list>
#include <memory>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#include "duet/error.h"

namespace duet::lua {

// Thrown by the check_* helpers; guard() raises its message as a Lua error.
class ArgError : public Error {
public:
    using Error::Error;
};

// "bad argument #arg to 'fname' (message)", with the function name found as luaL_argerror does.
[[noreturn]] void arg_error(lua_State* L, int arg, std::string_view message);
// "bad argument #arg to 'fname' (tname expected, got typename)".
[[noreturn]] void type_error(lua_State* L, int arg, std::string_view tname);

// Runs body(), which returns the number of results; any exception becomes a Lua error.
template <class Body>
int guard(lua_State* L, Body&& body) {
    try {
        return body();
    } catch (const std::bad_alloc&) {
        lua_pushliteral(L, "not enough memory");
    } catch (const std::exception& e) {
        lua_pushstring(L, e.what());
    } catch (...) {
        lua_pushliteral(L, "unknown C++ exception");
    }
    return lua_error(L);
}

std::string check_string(lua_State* L, int arg);
double check_number(lua_State* L, int arg);
long long check_integer(lua_State* L, int arg);
bool check_boolean(lua_State* L, int arg);
void check_table(lua_State* L, int arg);
std::string opt_string(lua_State* L, int arg, std::string_view def);
double opt_number(lua_State* L, int arg, double def);
long long opt_integer(lua_State* L, int arg, long long def);

// ---- classes ---------------------------------------------------------------------------

// The Lua class name (the named metatable) of a C++ type, defined once beside the type, the way
// lauxlib defines LUA_FILEHANDLE once: the vocabulary types in duet/lua_classes.h, a plug-in's
// own types in its wrap_<plugin>.h. The overloads below without a name use it, so a type and its
// name cannot be paired wrongly (which would be undefined behaviour).
template <class T>
inline constexpr const char* class_name = nullptr;
template <class T>
constexpr const char* named() {
    static_assert(class_name<T> != nullptr, "no duet::lua::class_name<T> for this type (define it beside the type)");
    return class_name<T>;
}

// Creates (or extends) the metatable `name` with these methods on __index, a __gc that
// releases the shared_ptr<T>, the `metamethods` (__tostring, __len, ...; may be null) and, unless
// they hold one, a __tostring "name: 0x...". Call once per binding file.
template <class T>
void define_class(lua_State* L, const char* name, const luaL_Reg* methods, const luaL_Reg* metamethods = nullptr);

template <class T>
void push_object(lua_State* L, const char* name, std::shared_ptr<T> object);

// The object at `arg`, which must carry the metatable `name`; throws an ArgError otherwise
// ("duet.Song expected, got table").
template <class T>
const std::shared_ptr<T>& check_object(lua_State* L, int arg, const char* name);

// The object if the value at `arg` carries metatable `name`, else nullptr.
template <class T>
std::shared_ptr<T> test_object(lua_State* L, int arg, const char* name);

// The same four with the type's own class_name<T>.
template <class T>
void define_class(lua_State* L, const luaL_Reg* methods, const luaL_Reg* metamethods = nullptr) {
    define_class<T>(L, named<T>(), methods, metamethods);
}
template <class T>
void push_object(lua_State* L, std::shared_ptr<T> object) { push_object<T>(L, named<T>(), std::move(object)); }
template <class T>
const std::shared_ptr<T>& check_object(lua_State* L, int arg) { return check_object<T>(L, arg, named<T>()); }
template <class T>
std::shared_ptr<T> test_object(lua_State* L, int arg) { return test_object<T>(L, arg, named<T>()); }

// ---- option tables ---------------------------------------------------------------------

// Reads a table of named options, checking names and types:
//
//     Options o(L, 1, "danceplan.generate", {"song", "rules", "moves", "seed"});
//     auto seed = o.integer("seed", 7);
//
// Unknown keys fail with "danceplan.generate: unknown option 'sead' (did you mean 'seed'?;
// expected one of: song, rules, moves, seed)". Wrong types name the option.
class Options {
public:
    Options(lua_State* L, int arg, std::string fname, std::initializer_list<const char*> known);
    bool has(const char* key) const;
    double number(const char* key, double def) const;
    long long integer(const char* key, long long def) const;
    bool boolean(const char* key, bool def) const;
    std::string string(const char* key, std::string_view def) const;
    // One of `choices` (an error lists them).
    std::string choice(const char* key, std::string_view def, std::initializer_list<const char*> choices) const;
    // Pushes the field's value (nil if absent) and returns its Lua type.
    int push(const char* key) const;
    // A required field (an error says so when missing).
    void require(const char* key) const;
    // An object field of class class_name<T>: nullptr when absent (an error when `required`),
    // an error naming the class when it is something else.
    template <class T>
    std::shared_ptr<T> object(const char* key, bool required = false) const;
    int index() const { return arg_; }
    const std::string& function_name() const { return fname_; }
    [[noreturn]] void fail(const char* key, std::string_view expected) const;

private:
    lua_State* L_;
    int arg_;
    std::string fname_;
};

// Sets t[key] = value on the table at the top of the stack.
void set_field(lua_State* L, const char* key, double value);
void set_field(lua_State* L, const char* key, long long value);
void set_field(lua_State* L, const char* key, int value);
void set_field(lua_State* L, const char* key, const std::string& value);
void set_field(lua_State* L, const char* key, const char* value);
void set_field_bool(lua_State* L, const char* key, bool value);
// Sets t[key] = value only when it is finite: a figure that could not be measured (NaN) is absent.
void set_field_measured(lua_State* L, const char* key, double value);

// ---- result tables ---------------------------------------------------------------------

// A number that may not have been measured: set_fields leaves it out unless it is finite (as
// set_field_measured does).
struct Measured {
    double value;
};
inline Measured measured(double value) { return {value}; }
// A boolean field (a plain bool would be an integer, as with set_field).
struct Boolean {
    bool value;
};
inline Boolean boolean(bool value) { return {value}; }

// One named field of a table a binding returns, pushed as set_field would push it: an integer,
// a number, a string, boolean() or measured(). Another type (a pointer, an unsigned count) does
// not compile: cast it. A Field only points at its key and string (no copy), so make it inside
// the braced list passed to set_fields / push_fields, never keep one: a temporary string such as
// {"name", a + b} lives to the end of that call and no longer.
class Field {
public:
    Field(const char* key, int value) : key_(key), kind_(Integer), integer_(value) {}
    Field(const char* key, long long value) : key_(key), kind_(Integer), integer_(value) {}
    Field(const char* key, double value) : key_(key), kind_(Number), number_(value) {}
    Field(const char* key, Measured value) : key_(key), kind_(MeasuredNumber), number_(value.value) {}
    Field(const char* key, const std::string& value) : key_(key), kind_(String), string_(value) {}
    Field(const char* key, const char* value) : key_(key), kind_(String), string_(value) {}
    Field(const char* key, Boolean value) : key_(key), kind_(Bool), integer_(value.value) {}

    // Sets t[key] on the table at the top of the stack.
    void set(lua_State* L) const;

private:
    enum Kind { Integer, Number, MeasuredNumber, String, Bool };
    const char* key_;
    Kind kind_;
    long long integer_ = 0;
    double number_ = 0;
    std::string_view string_;
};

// Pushes a list (a Lua sequence, from 1) of one value per item, each pushed by push_item(item).
template <class T, class PushItem>
void push_list(lua_State* L, const std::vector<T>& items, PushItem push_item) {
    lua_createtable(L, int(items.size()), 0);
    for (size_t i = 0; i < items.size(); ++i) {
        push_item(items[i]);
        lua_rawseti(L, -2, lua_Integer(i + 1));
    }
}
// A list of the strings.
void push_strings(lua_State* L, const std::vector<std::string>& strings);

// Sets the fields, in order, on the table at the top of the stack.
void set_fields(lua_State* L, std::initializer_list<Field> fields);
// Pushes a new table holding the fields (sized for them).
void push_fields(lua_State* L, std::initializer_list<Field> fields);

// Registers `functions` as a new module table and pushes it (luaL_newlib with a guard
// against a nil table).
void new_module(lua_State* L, const luaL_Reg* functions);

// ---- implementation of the templates ----------------------------------------------------

namespace detail {
template <class T>
int gc(lua_State* L) {
    auto* slot = static_cast<std::shared_ptr<T>*>(lua_touserdata(L, 1));
    if (slot) slot->~shared_ptr<T>();
    return 0;
}
int tostring(lua_State* L);
void define_metatable(lua_State* L, const char* name, const luaL_Reg* methods, const luaL_Reg* metamethods, lua_CFunction gc);
[[noreturn]] void object_error(lua_State* L, int arg, const char* name);
} // namespace detail

template <class T>
void define_class(lua_State* L, const char* name, const luaL_Reg* methods, const luaL_Reg* metamethods) {
    detail::define_metatable(L, name, methods, metamethods, &detail::gc<T>);
}

template <class T>
void push_object(lua_State* L, const char* name, std::shared_ptr<T> object) {
    void* mem = lua_newuserdatauv(L, sizeof(std::shared_ptr<T>), 0);
    new (mem) std::shared_ptr<T>(std::move(object));
    if (luaL_getmetatable(L, name) != LUA_TTABLE) {
        lua_pop(L, 1);
        detail::define_metatable(L, name, nullptr, nullptr, &detail::gc<T>);
        luaL_getmetatable(L, name);
    }
    lua_setmetatable(L, -2);
}

template <class T>
std::shared_ptr<T> test_object(lua_State* L, int arg, const char* name) {
    auto* slot = static_cast<std::shared_ptr<T>*>(luaL_testudata(L, arg, name));
    return slot ? *slot : nullptr;
}

template <class T>
const std::shared_ptr<T>& check_object(lua_State* L, int arg, const char* name) {
    auto* slot = static_cast<std::shared_ptr<T>*>(luaL_testudata(L, arg, name));
    if (!slot || !*slot) detail::object_error(L, arg, name);
    return *slot;
}

template <class T>
std::shared_ptr<T> Options::object(const char* key, bool required) const {
    if (required) require(key);
    if (push(key) == LUA_TNIL) {
        lua_pop(L_, 1);
        return nullptr;
    }
    std::shared_ptr<T> obj = test_object<T>(L_, -1);
    lua_pop(L_, 1);
    if (!obj) fail(key, named<T>());
    return obj;
}

} // namespace duet::lua
