// plugin_log.h: the danceplan plug-in's log (duet/plugin_log.h), attached in plugin.cpp.
#pragma once

#include "duet/plugin_log.h"

namespace duet::danceplan {

const PluginLog& plugin_log();

} // namespace duet::danceplan
