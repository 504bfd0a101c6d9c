// The plug-in loader against fixture plug-ins, one per failure it reports.
#include <doctest/doctest.h>

#include <lua.hpp>

#include <string>

#include "duet/host.h"
#include "duet/lua_host.h"

using duet::Host;
using duet::PluginRecord;
using duet::PluginStatus;

namespace {

const std::string fixtures = std::string(DUET_FIXTURE_DIR) + "/fixtures";
const std::string dup_dir = std::string(DUET_FIXTURE_DIR) + "/dup";

const PluginRecord& record_for(const Host& host, const std::string& stem) {
    for (const auto& r : host.plugins())
        if (r.file == fixtures + "/" + stem + ".so" || r.file == dup_dir + "/" + stem + ".so") return r;
    FAIL("no record for " << stem);
    static PluginRecord none;
    return none;
}

// Runs a chunk and returns its error message, or "" when it succeeded.
std::string run(Host& host, const std::string& code) {
    lua_State* L = host.lua();
    if (luaL_loadstring(L, code.c_str()) != LUA_OK || lua_pcall(L, 0, 0, 0) != LUA_OK) {
        std::string message = lua_tostring(L, -1);
        lua_pop(L, 1);
        return message;
    }
    return "";
}

} // namespace

TEST_CASE("every failure is its own result, with the file and the reason") {
    Host host({fixtures, dup_dir});
    std::vector<std::string> logged;
    host.set_log_sink([&](int, std::string_view, std::string_view m) { logged.emplace_back(m); });
    host.load_all();

    const auto& good = record_for(host, "good");
    CHECK(good.status == PluginStatus::Loaded);
    CHECK(good.id == "test.good");
    CHECK(good.version == "1.2.3");
    CHECK(good.lua_module == "good");

    const auto& garbage = record_for(host, "not_a_library");
    CHECK(garbage.status == PluginStatus::CannotOpen);
    CHECK(garbage.error.find(fixtures + "/not_a_library.so: cannot open: ") == 0);
    CHECK(garbage.error.find("not_a_library.so") != std::string::npos);

    const auto& no_entry = record_for(host, "no_entry");
    CHECK(no_entry.status == PluginStatus::NoEntry);
    CHECK(no_entry.error == fixtures + "/no_entry.so: no entry symbol 'duet_plugin_entry' (is it a duet plug-in?)");

    const auto& major = record_for(host, "abi_major");
    CHECK(major.status == PluginStatus::IncompatibleAbi);
    CHECK(major.error == fixtures + "/abi_major.so: incompatible ABI: built for ABI 2.0, host has 1.0");

    const auto& minor = record_for(host, "abi_minor");
    CHECK(minor.status == PluginStatus::IncompatibleAbi);
    CHECK(minor.error == fixtures + "/abi_minor.so: incompatible ABI: built for ABI 1.9, host has 1.0");

    const auto& size = record_for(host, "struct_size");
    CHECK(size.status == PluginStatus::WrongStructSize);
    CHECK(size.error.find("wrong entry struct size " + std::to_string(sizeof(duet_plugin) - 8)) != std::string::npos);

    const auto& init = record_for(host, "init_fails");
    CHECK(init.status == PluginStatus::InitFailed);
    CHECK(init.error == fixtures + "/init_fails.so: init failed: the fixture refuses to start");

    const auto& duplicate = record_for(host, "duplicate");
    CHECK(duplicate.status == PluginStatus::DuplicateId);
    CHECK(duplicate.error == dup_dir + "/duplicate.so: duplicate id 'test.good' (already provided by " + fixtures + "/good.so)");
    bool warned = false;
    for (auto& m : logged)
        if (m.find("duplicate plug-in id 'test.good'") != std::string::npos && m.find(fixtures + "/good.so") != std::string::npos &&
            m.find(dup_dir + "/duplicate.so") != std::string::npos)
            warned = true;
    CHECK(warned);
}

TEST_CASE("require loads a plug-in's module on first use, and a broken one fails with its reason") {
    Host host({fixtures});
    CHECK(run(host, "local good = require 'good'; assert(good.greet('duet') == 'hello, duet')") == "");
    CHECK(record_for(host, "good").status == PluginStatus::Loaded);
    // Nothing else was initialized by that require.
    for (const auto& r : host.plugins())
        if (r.id != "test.good") CHECK(r.status != PluginStatus::Loaded);

    std::string e = run(host, "require 'init_fails'");
    CHECK(e.find("init failed: the fixture refuses to start") != std::string::npos);
    e = run(host, "require 'abi_major'");
    CHECK(e.find("built for ABI 2.0, host has 1.0") != std::string::npos);
    e = run(host, "require 'not_a_library'");
    CHECK(e.find("cannot open") != std::string::npos);
    e = run(host, "require 'nothing_provides_this'");
    CHECK(e.find("no duet plug-in provides 'nothing_provides_this'") != std::string::npos);
    // The host is still alive and usable.
    CHECK(run(host, "assert(require('good').greet() == 'hello, world')") == "");
}

TEST_CASE("the search order decides which of two plug-ins with one id wins") {
    Host host({dup_dir, fixtures});
    host.set_log_sink([](int, std::string_view, std::string_view) {});
    host.discover();
    CHECK(record_for(host, "duplicate").status == PluginStatus::Found);
    CHECK(record_for(host, "good").status == PluginStatus::DuplicateId);
}

TEST_CASE("services: the host's own, published ones, and a missing one") {
    Host host({fixtures});
    CHECK(host.service("duet.log/1") != nullptr);
    CHECK(host.service("duet.lua/1") != nullptr);
    CHECK(host.service("duet.no-such/1") == nullptr);
    int value = 42;
    CHECK(host.add_service("test.value/1", &value));
    CHECK_FALSE(host.add_service("test.value/1", &value));
    CHECK(host.service("test.value/1") == &value);
    auto* lua = static_cast<const duet_lua_v1*>(host.service("duet.lua/1"));
    CHECK(lua->state() == host.lua());
}

TEST_CASE("duet.plugins() lists every plug-in with its status") {
    Host host({fixtures});
    host.set_log_sink([](int, std::string_view, std::string_view) {});
    CHECK(run(host, R"(
        local seen = {}
        for _, p in ipairs(duet.plugins()) do seen[p.file:match('([^/]+)%.so$')] = p end
        assert(seen.good.id == 'test.good' and seen.good.status == 'loaded', seen.good.status)
        assert(seen.good.description == 'A good fixture plug-in')
        assert(seen.init_fails.status == 'init failed')
        assert(seen.abi_major.error:find('built for ABI 2.0, host has 1.0', 1, true))
    )") == "");
}
