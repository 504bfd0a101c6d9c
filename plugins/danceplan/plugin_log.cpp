// plugin_log.cpp: forwarding warnings to the host log.
#include "plugin_log.h"

#include <cstdio>

namespace duet::danceplan {

static const duet_log_v1* g_log = nullptr;

void set_log(const duet_log_v1* log) { g_log = log; }

void log_warning(const std::string& message) {
    if (g_log && g_log->log) g_log->log(DUET_LOG_WARN, "danceplan", message.c_str());
    else std::fprintf(stderr, "danceplan: warning: %s\n", message.c_str());
}

} // namespace duet::danceplan
