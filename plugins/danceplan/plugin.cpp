// plugin.cpp: the danceplan plug-in's entry point and registration (the module is in
// wrap_danceplan.cpp).
#include "duet/plugin.h"
#include "plugin_log.h"
#include "wrap_danceplan.h"

namespace {

int init(const duet_host* host, char*, size_t) {
    duet::danceplan::set_log(static_cast<const duet_log_v1*>(host->get_service(host, "duet.log/1")));
    return 0;
}

void deinit() { duet::danceplan::set_log(nullptr); }

} // namespace

DUET_PLUGIN("duet.danceplan", "1.0.0", "Rules, moves, automatic generation and the danceplan file",
            "danceplan", nullptr, init, deinit, duet::danceplan::open_module);
