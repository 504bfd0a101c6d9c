// plugin_log.h: the plug-in's messages to the host log (the duet.log/1 service).
#pragma once

#include <string>

#include "duet/plugin.h"

namespace duet::danceplan {

// Remembers the host's log service (nullptr: messages go to standard error).
void set_log(const duet_log_v1* log);
void log_warning(const std::string& message);

} // namespace duet::danceplan
