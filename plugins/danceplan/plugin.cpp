// plugin.cpp: the danceplan plug-in's entry point. require "danceplan" gives load_rules,
// load_moves, load, parse*, generate and lint.
#include "duet/luax.h"
#include "duet/plugin.h"
#include "plugin_log.h"
#include "wrap_danceplan.h"

namespace {

const luaL_Reg kFunctions[] = {
    {"load_rules", duet::danceplan::wrap_load_rules},
    {"load_moves", duet::danceplan::wrap_load_moves},
    {"load", duet::danceplan::wrap_load},
    {"parse_rules", duet::danceplan::wrap_parse_rules},
    {"parse_moves", duet::danceplan::wrap_parse_moves},
    {"parse", duet::danceplan::wrap_parse},
    {"generate", duet::danceplan::wrap_generate},
    {"lint", duet::danceplan::wrap_lint},
    {nullptr, nullptr},
};

int init(const duet_host* host, char*, size_t) {
    duet::danceplan::set_log(static_cast<const duet_log_v1*>(host->get_service(host, "duet.log/1")));
    return 0;
}

void deinit() { duet::danceplan::set_log(nullptr); }

int open_danceplan(lua_State* L) {
    return duet::lua::guard(L, [&] {
        duet::danceplan::define_rules_class(L);
        duet::danceplan::define_moves_class(L);
        duet::danceplan::define_plan_class(L);
        duet::lua::new_module(L, kFunctions);
        return 1;
    });
}

} // namespace

DUET_PLUGIN("duet.danceplan", "1.0.0", "Rules, moves, automatic generation and the danceplan file",
            "danceplan", nullptr, init, deinit, open_danceplan);
