// The binding helpers: exceptions become Lua errors, argument and option messages.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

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

TEST_CASE("set_fields pushes each field as set_field would: integers, numbers, strings, booleans, measured") {
    State s;
    const std::string name = "Mambo";
    const bool held = true;
    duet::lua::push_fields(s.L, {{"count", 3}, {"big", 5000000000LL}, {"ratio", 0.5}, {"whole", 2.0}, {"move", name},
                                 {"foot", "left"}, {"flag", held}, {"joined", duet::lua::boolean(held)},
                                 {"fid", duet::lua::measured(1.25)}, {"unmeasured", duet::lua::measured(NAN)},
                                 {"infinite", duet::lua::measured(INFINITY)}});
    lua_setglobal(s.L, "t");
    CHECK(s.run("assert(math.type(t.count) == 'integer' and t.count == 3)") == "");
    CHECK(s.run("assert(math.type(t.big) == 'integer' and t.big == 5000000000)") == "");
    CHECK(s.run("assert(math.type(t.ratio) == 'float' and t.ratio == 0.5)") == "");
    CHECK(s.run("assert(math.type(t.whole) == 'float')") == "");  // a double stays a float, as set_field(double)
    CHECK(s.run("assert(t.move == 'Mambo' and t.foot == 'left')") == "");
    CHECK(s.run("assert(t.flag == 1)") == "");  // a plain bool is an integer, as set_field(int)
    CHECK(s.run("assert(t.joined == true)") == "");
    CHECK(s.run("assert(t.fid == 1.25 and t.unmeasured == nil and t.infinite == nil)") == "");
    CHECK(s.run("local n = 0; for _ in pairs(t) do n = n + 1 end; assert(n == 9)") == "");
}

TEST_CASE("push_list and push_strings make Lua sequences from 1") {
    State s;
    duet::lua::push_strings(s.L, {"a", "b", "c"});
    lua_setglobal(s.L, "names");
    CHECK(s.run("assert(#names == 3 and names[1] == 'a' and names[3] == 'c')") == "");
    const std::vector<int> beats = {4, 8};
    duet::lua::push_list(s.L, beats, [&](int b) { duet::lua::push_fields(s.L, {{"beat", b}}); });
    lua_setglobal(s.L, "list");
    CHECK(s.run("assert(#list == 2 and list[1].beat == 4 and list[2].beat == 8)") == "");
    duet::lua::push_strings(s.L, {});
    lua_setglobal(s.L, "empty");
    CHECK(s.run("assert(type(empty) == 'table' and #empty == 0)") == "");
}

TEST_CASE("define_class takes metamethods, and a given __tostring wins over the default") {
    State s;
    static const luaL_Reg methods[] = {{"value", thing_value}, {nullptr, nullptr}};
    static const luaL_Reg meta[] = {{"__tostring", [](lua_State* L) { return lua_pushliteral(L, "a thing"), 1; }},
                                    {"__len", [](lua_State* L) { return lua_pushinteger(L, 42), 1; }},
                                    {nullptr, nullptr}};
    duet::lua::define_class<Thing>(s.L, "test.Other", methods, meta);
    lua_register(s.L, "make_other", [](lua_State* L) {
        duet::lua::push_object(L, "test.Other", std::make_shared<Thing>());
        return 1;
    });
    CHECK(s.run("local t = make_other(); assert(tostring(t) == 'a thing' and #t == 42 and t.value)") == "");
}
