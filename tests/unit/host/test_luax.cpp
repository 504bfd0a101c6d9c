// The binding helpers: exceptions become Lua errors, argument and option messages.
#include <doctest/doctest.h>

#include <string>

#include "duet/luax.h"

namespace {

struct Thing {
    int value = 0;
    static inline int alive = 0;
    Thing() { ++alive; }
    ~Thing() { --alive; }
};

int thing_value(lua_State* L) {
    return duet::lua::guard(L, [&] {
        lua_pushinteger(L, duet::lua::check_object<Thing>(L, 1, "test.Thing")->value);
        return 1;
    });
}

int make_thing(lua_State* L) {
    return duet::lua::guard(L, [&] {
        auto t = std::make_shared<Thing>();
        t->value = int(duet::lua::check_integer(L, 1));
        duet::lua::push_object(L, "test.Thing", t);
        return 1;
    });
}

int throws(lua_State* L) {
    return duet::lua::guard(L, [&]() -> int { throw duet::Error("file.xml:12: something precise"); });
}

int takes_options(lua_State* L) {
    return duet::lua::guard(L, [&] {
        duet::lua::Options o(L, 1, "test.generate", {"seed", "song", "mode"});
        lua_pushinteger(L, o.integer("seed", 7));
        lua_pushstring(L, o.choice("mode", "fast", {"fast", "exact"}).c_str());
        return 2;
    });
}

struct State {
    lua_State* L = luaL_newstate();
    State() {
        luaL_openlibs(L);
        static const luaL_Reg methods[] = {{"value", thing_value}, {nullptr, nullptr}};
        duet::lua::define_class<Thing>(L, "test.Thing", methods);
        lua_register(L, "make_thing", make_thing);
        lua_register(L, "throws", throws);
        lua_register(L, "takes_options", takes_options);
    }
    ~State() { lua_close(L); }
    std::string run(const char* code) {
        if (luaL_dostring(L, code) != LUA_OK) {
            std::string e = lua_tostring(L, -1);
            lua_pop(L, 1);
            return e;
        }
        return "";
    }
};

} // namespace

TEST_CASE("objects carry their class, free their C++ value, and print their name") {
    {
        State s;
        CHECK(s.run("local t = make_thing(5); assert(t:value() == 5); assert(tostring(t):find('^test.Thing: '))") == "");
        CHECK(s.run("local t = make_thing(1); t = nil; collectgarbage(); collectgarbage()") == "");
        CHECK(s.run("make_thing(2).value({})").find("test.Thing expected, got table") != std::string::npos);
    }
    CHECK(Thing::alive == 0);
}

TEST_CASE("a C++ exception becomes a Lua error with its message") {
    State s;
    CHECK(s.run("throws()") == "file.xml:12: something precise");
    CHECK(s.run("local ok, e = pcall(throws); assert(not ok and e:find('something precise'))") == "");
}

TEST_CASE("argument errors read like luaL_argerror's") {
    State s;
    CHECK(s.run("make_thing('x')") == "bad argument #1 to 'make_thing' (integer expected, got string)");
    CHECK(s.run("make_thing(1.5)") == "bad argument #1 to 'make_thing' (number has no integer representation)");
}

TEST_CASE("options: unknown names, wrong types and choices are named") {
    State s;
    CHECK(s.run("local a, b = takes_options{}; assert(a == 7 and b == 'fast')") == "");
    CHECK(s.run("local a = takes_options{seed = 3}; assert(a == 3)") == "");
    CHECK(s.run("takes_options{sead = 3}") ==
          "test.generate: unknown option 'sead' (did you mean 'seed'?); expected one of: seed, song, mode");
    CHECK(s.run("takes_options{seed = 'x'}") == "test.generate: option 'seed': integer expected, got string x");
    CHECK(s.run("takes_options{mode = 'slow'}") == "test.generate: option 'mode': 'slow' is not one of: fast, exact");
    CHECK(s.run("takes_options(5)") == "test.generate: options table expected, got number");
}
