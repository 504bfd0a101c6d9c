// plugin.cpp: the danceplan plug-in's entry point and registration (the module is in
// wrap_danceplan.cpp).
#include "duet/plugin.h"
#include "plugin_log.h"
#include "wrap_danceplan.h"

namespace duet::danceplan {

namespace {
PluginLog g_log("danceplan");
}

const PluginLog& plugin_log() { return g_log; }

} // namespace duet::danceplan

namespace {

int init(const duet_host* host, char*, size_t) {
    duet::danceplan::g_log.attach(host);
    return 0;
}

void deinit() { duet::danceplan::g_log.detach(); }

} // namespace

DUET_PLUGIN("duet.danceplan", "1.0.0", "Rules, moves, automatic generation and the danceplan file",
            "danceplan", nullptr, init, deinit, duet::danceplan::open_module);
