// duet/plugin_log.h: a plug-in's messages to the host's log, the one route for warnings and
// notes (the duet.log/1 service of duet/plugin.h; the host filters by DUET_LOG and writes
// "duet: warning: <source>: <message>" to standard error).
//
// Each plug-in that logs keeps one PluginLog, attaches it in its init() and detaches it in its
// deinit(). Before init (or in a host without the service) the messages still reach standard
// error, in the host's format, so nothing a user should see is lost.
#pragma once

#include "duet/plugin.h"

#include <cstdio>
#include <string>

namespace duet {

class PluginLog {
public:
    explicit PluginLog(const char* source) : source_(source) {}

    void attach(const duet_host* host) {
        service_ = host ? static_cast<const duet_log_v1*>(host->get_service(host, "duet.log/1")) : nullptr;
    }
    void detach() { service_ = nullptr; }

    void write(int level, const std::string& message) const {
        if (service_ && service_->log) {
            service_->log(level, source_, message.c_str());
            return;
        }
        if (level < DUET_LOG_INFO) return;  // debug notes need the host's DUET_LOG=debug
        static const char* const names[] = {"debug", "info", "warning", "error"};  // as the host writes them
        std::fprintf(stderr, "duet: %s: %s: %s\n", names[level < 0 ? 0 : level > 3 ? 3 : level], source_, message.c_str());
    }
    void warn(const std::string& message) const { write(DUET_LOG_WARN, message); }
    void info(const std::string& message) const { write(DUET_LOG_INFO, message); }

private:
    const char* source_;
    const duet_log_v1* service_ = nullptr;
};

} // namespace duet
