// duet/host.h: the host — plug-in discovery and loading, the service registry, the Lua state.
//
// One Host per process. It finds plug-in files in its search folders, reads each one's entry
// (duet/plugin.h) without running it, and initializes a plug-in only when it is needed: on the
// first `require` of its Lua module, when a service it declares is asked for, or on load_all().
// Every failure is recorded on the plug-in's record with its reason; none takes the host down.
#pragma once

#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "duet/plugin.h"

struct lua_State;

namespace duet {

enum class PluginStatus {
    Found,          // entry read and accepted, not initialized yet
    Loaded,         // init() succeeded
    CannotOpen,     // dlopen failed
    NoEntry,        // no duet_plugin_entry symbol
    IncompatibleAbi,
    WrongStructSize,
    InitFailed,
    DuplicateId,    // another file with the same id came first in the search order
};

const char* to_string(PluginStatus status);

struct PluginRecord {
    std::string file;
    std::string id, version, description, lua_module;
    std::vector<std::string> services;
    PluginStatus status = PluginStatus::Found;
    std::string error;  // "path: reason" for every failed status
    void* handle = nullptr;
    const duet_plugin* entry = nullptr;
    bool ok() const { return status == PluginStatus::Found || status == PluginStatus::Loaded; }
};

using LogSink = std::function<void(int level, std::string_view source, std::string_view message)>;

class Host {
public:
    // `search_dirs` in order of priority (see default_search_dirs).
    explicit Host(std::vector<std::string> search_dirs);
    ~Host();
    Host(const Host&) = delete;
    Host& operator=(const Host&) = delete;

    // --plugin-path folders, then DUET_PLUGIN_PATH (colon-separated), then <exe>/../lib/duet/plugins.
    static std::vector<std::string> default_search_dirs(const std::vector<std::string>& plugin_paths);
    // The folder of the running executable, and <exe>/../share/duet.
    static std::string executable_dir();
    static std::string share_dir();

    const std::vector<std::string>& search_dirs() const { return search_dirs_; }

    // Reads the entries of every plug-in file in the search folders (once); does not init.
    void discover();
    // Discovers, then initializes every plug-in. Returns the records.
    const std::deque<PluginRecord>& load_all();
    const std::deque<PluginRecord>& plugins() const { return plugins_; }

    // Reads one file's entry and adds it to the records (used by discovery and by tests).
    PluginRecord& add_file(const std::string& path);

    // The plug-in providing Lua module `name`, or nullptr. Looks for <dir>/<name>.so first
    // (the convention), then discovers everything.
    PluginRecord* find_module(std::string_view name);
    // Initializes the plug-in if needed; false (and the reason in record.error) on failure.
    bool init(PluginRecord& record);

    const void* service(std::string_view id);
    bool add_service(std::string_view id, const void* service);

    void log(int level, std::string_view source, std::string_view message) const;
    void set_log_sink(LogSink sink) { sink_ = std::move(sink); }
    // Messages below this level are dropped (DUET_LOG=debug|info|warn|error sets it; default info).
    void set_log_level(int level) { log_level_ = level; }

    lua_State* lua() const { return L_; }
    static Host* current();  // the host whose Lua state is live (for the duet.lua/1 service)

private:
    PluginRecord* find_id(std::string_view id);
    PluginRecord* probe(const std::string& path);

    std::vector<std::string> search_dirs_;
    std::deque<PluginRecord> plugins_;  // a deque: records keep their address as it grows
    std::vector<PluginRecord*> init_order_;
    std::map<std::string, const void*, std::less<>> services_;
    bool discovered_ = false;
    duet_host abi_{};
    LogSink sink_;
    int log_level_ = DUET_LOG_INFO;
    lua_State* L_ = nullptr;
};

} // namespace duet
