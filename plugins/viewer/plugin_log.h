// plugin_log.h: the viewer plug-in's log (duet/plugin_log.h), attached in plugin.cpp.
#pragma once

#include "duet/plugin_log.h"

namespace duet::viewer {

const PluginLog& plugin_log();

} // namespace duet::viewer
