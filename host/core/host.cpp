// Plug-in discovery, loading and the service registry (duet/host.h).
#include "duet/host.h"

#include <dlfcn.h>
#include <lua.hpp>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "duet/lua_host.h"

namespace duet {
namespace fs = std::filesystem;

namespace {

Host* g_current = nullptr;

const char* level_name(int level) {
    switch (level) {
    case DUET_LOG_DEBUG: return "debug";
    case DUET_LOG_INFO: return "info";
    case DUET_LOG_WARN: return "warning";
    default: return "error";
    }
}

// The C functions behind duet_host and the host's own services.
const void* abi_get_service(const duet_host* h, const char* id) {
    if (!h || !id) return nullptr;
    return static_cast<Host*>(h->host_data)->service(id);
}

int abi_add_service(const duet_host* h, const char* id, const void* service) {
    if (!h || !id || !service) return -1;
    return static_cast<Host*>(h->host_data)->add_service(id, service) ? 0 : -1;
}

void log_service_log(int level, const char* source, const char* message) {
    if (g_current) g_current->log(level, source ? source : "?", message ? message : "");
}
const duet_log_v1 log_service{&log_service_log};

lua_State* lua_service_state() { return g_current ? g_current->lua() : nullptr; }
const duet_lua_v1 lua_service{&lua_service_state};

bool is_plugin_file(const fs::path& p) { return p.extension() == ".so"; }

} // namespace

const char* to_string(PluginStatus status) {
    switch (status) {
    case PluginStatus::Found: return "found";
    case PluginStatus::Loaded: return "loaded";
    case PluginStatus::CannotOpen: return "cannot open";
    case PluginStatus::NoEntry: return "no entry symbol";
    case PluginStatus::IncompatibleAbi: return "incompatible ABI";
    case PluginStatus::WrongStructSize: return "wrong struct size";
    case PluginStatus::InitFailed: return "init failed";
    case PluginStatus::DuplicateId: return "duplicate id";
    }
    return "?";
}

Host::Host(std::vector<std::string> search_dirs) : search_dirs_(std::move(search_dirs)) {
    abi_.abi_major = DUET_ABI_MAJOR;
    abi_.abi_minor = DUET_ABI_MINOR;
    abi_.struct_size = sizeof(duet_host);
    abi_.get_service = &abi_get_service;
    abi_.add_service = &abi_add_service;
    abi_.host_data = this;
    if (const char* level = std::getenv("DUET_LOG")) {
        std::string l = level;
        log_level_ = l == "debug" ? DUET_LOG_DEBUG : l == "warn" ? DUET_LOG_WARN : l == "error" ? DUET_LOG_ERROR : DUET_LOG_INFO;
    }
    services_["duet.log/1"] = &log_service;
    services_["duet.lua/1"] = &lua_service;
    g_current = this;
    L_ = open_lua_state(*this);
}

Host::~Host() {
    // Lua first: its objects' __gc functions live in the plug-ins.
    if (L_) lua_close(L_);
    L_ = nullptr;
    for (auto it = init_order_.rbegin(); it != init_order_.rend(); ++it)
        if ((*it)->entry && (*it)->entry->deinit) (*it)->entry->deinit();
    // The plug-in libraries stay mapped until the process ends, as most hosts do: the
    // libraries they pulled in (libfluidsynth's libgomp, Mesa) keep globals that outlive any
    // deinit, and LeakSanitizer, which runs at exit, needs them mapped to see those roots and
    // to name the frames of a real leak.
    if (g_current == this) g_current = nullptr;
}

Host* Host::current() { return g_current; }

std::string Host::executable_dir() {
    std::error_code ec;
    auto exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string(".") : exe.parent_path().string();
}

std::string Host::share_dir() { return (fs::path(executable_dir()) / ".." / "share" / "duet").lexically_normal().string(); }

std::vector<std::string> Host::default_search_dirs(const std::vector<std::string>& plugin_paths) {
    std::vector<std::string> dirs = plugin_paths;
    if (const char* env = std::getenv("DUET_PLUGIN_PATH")) {
        std::string list = env;
        size_t start = 0;
        while (start <= list.size()) {
            size_t end = list.find(':', start);
            if (end == std::string::npos) end = list.size();
            if (end > start) dirs.push_back(list.substr(start, end - start));
            start = end + 1;
        }
    }
    dirs.push_back((fs::path(executable_dir()) / ".." / "lib" / "duet" / "plugins").lexically_normal().string());
    return dirs;
}

void Host::log(int level, std::string_view source, std::string_view message) const {
    if (level < log_level_) return;
    if (sink_) {
        sink_(level, source, message);
        return;
    }
    std::fprintf(stderr, "duet: %s: %.*s: %.*s\n", level_name(level), int(source.size()), source.data(),
                 int(message.size()), message.data());
}

PluginRecord* Host::probe(const std::string& path) {
    for (auto& r : plugins_)
        if (r.file == path) return &r;
    return &add_file(path);
}

PluginRecord& Host::add_file(const std::string& path) {
    PluginRecord& r = plugins_.emplace_back();
    r.file = path;
    auto fail = [&](PluginStatus status, const std::string& why) -> PluginRecord& {
        r.status = status;
        r.error = path + ": " + why;
        return r;
    };
    r.handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!r.handle) {
        const char* why = dlerror();
        return fail(PluginStatus::CannotOpen, std::string("cannot open: ") + (why ? why : "unknown error"));
    }
    dlerror();
    auto* entry = static_cast<const duet_plugin*>(dlsym(r.handle, "duet_plugin_entry"));
    if (!entry) return fail(PluginStatus::NoEntry, "no entry symbol 'duet_plugin_entry' (is it a duet plug-in?)");
    auto abi = [](uint32_t major, uint32_t minor) { return std::to_string(major) + "." + std::to_string(minor); };
    if (entry->abi_major != DUET_ABI_MAJOR || entry->abi_minor > DUET_ABI_MINOR)
        return fail(PluginStatus::IncompatibleAbi, "incompatible ABI: built for ABI " + abi(entry->abi_major, entry->abi_minor) +
                                                       ", host has " + abi(DUET_ABI_MAJOR, DUET_ABI_MINOR));
    // ABI 1.0 is the first: every plug-in of major 1 has this struct exactly. A later minor
    // that appends fields will accept the smaller sizes of older minors here.
    if (entry->struct_size != sizeof(duet_plugin))
        return fail(PluginStatus::WrongStructSize, "wrong entry struct size " + std::to_string(entry->struct_size) +
                                                       " (ABI " + abi(entry->abi_major, entry->abi_minor) + " has " +
                                                       std::to_string(sizeof(duet_plugin)) + ")");
    if (!entry->id || !*entry->id) return fail(PluginStatus::NoEntry, "the entry has no id");
    r.entry = entry;
    r.id = entry->id;
    r.version = entry->version ? entry->version : "";
    r.description = entry->description ? entry->description : "";
    r.lua_module = entry->lua_module ? entry->lua_module : "";
    for (const char* const* s = entry->services; s && *s; ++s) r.services.emplace_back(*s);
    for (auto& other : plugins_) {
        if (&other != &r && other.ok() && other.id == r.id) {
            r.entry = nullptr;
            log(DUET_LOG_WARN, "host", "duplicate plug-in id '" + r.id + "': using " + other.file + ", ignoring " + path);
            return fail(PluginStatus::DuplicateId, "duplicate id '" + r.id + "' (already provided by " + other.file + ")");
        }
    }
    return r;
}

void Host::discover() {
    if (discovered_) return;
    discovered_ = true;
    for (const auto& dir : search_dirs_) {
        std::error_code ec;
        std::vector<std::string> files;
        for (const auto& e : fs::directory_iterator(dir, ec))
            if (is_plugin_file(e.path())) files.push_back(e.path().string());
        std::sort(files.begin(), files.end());  // a stable order whatever the file system says
        for (const auto& f : files) probe(f);
    }
}

const std::deque<PluginRecord>& Host::load_all() {
    discover();
    for (auto& r : plugins_)
        if (r.ok()) init(r);
    return plugins_;
}

PluginRecord* Host::find_id(std::string_view id) {
    for (auto& r : plugins_)
        if (r.ok() && r.id == id) return &r;
    return nullptr;
}

PluginRecord* Host::find_module(std::string_view name) {
    // A failed record for the module also counts: require then reports its reason.
    auto match = [&]() -> PluginRecord* {
        PluginRecord* failed = nullptr;
        for (auto& r : plugins_) {
            if (r.ok() && r.lua_module == name) return &r;
            if (!r.ok() && !failed && fs::path(r.file).stem() == name) failed = &r;
        }
        return failed;
    };
    if (PluginRecord* r = match()) return r;
    if (!discovered_) {
        for (const auto& dir : search_dirs_) {  // the convention first: <dir>/<name>.so
            fs::path p = fs::path(dir) / (std::string(name) + ".so");
            std::error_code ec;
            if (fs::exists(p, ec)) {
                PluginRecord* r = probe(p.string());
                if (r->ok() && r->lua_module == name) return r;
                break;
            }
        }
        discover();
    }
    return match();
}

bool Host::init(PluginRecord& r) {
    if (r.status == PluginStatus::Loaded) return true;
    if (!r.ok()) return false;
    if (r.entry->init) {
        char message[512] = {0};
        int rc = r.entry->init(&abi_, message, sizeof message - 1);
        if (rc != 0) {
            r.status = PluginStatus::InitFailed;
            r.error = r.file + ": init failed: " + (message[0] ? message : ("returned " + std::to_string(rc)));
            return false;
        }
    }
    r.status = PluginStatus::Loaded;
    init_order_.push_back(&r);
    return true;
}

const void* Host::service(std::string_view id) {
    auto it = services_.find(id);
    if (it != services_.end()) return it->second;
    // Not published yet: load the plug-in that declares it.
    discover();
    for (auto& r : plugins_) {
        if (r.ok() && r.status != PluginStatus::Loaded &&
            std::find(r.services.begin(), r.services.end(), id) != r.services.end()) {
            if (init(r)) {
                it = services_.find(id);
                if (it != services_.end()) return it->second;
            }
        }
    }
    return nullptr;
}

bool Host::add_service(std::string_view id, const void* service) {
    if (services_.count(id)) {
        log(DUET_LOG_WARN, "host", "service '" + std::string(id) + "' is already published; the first one stays");
        return false;
    }
    services_.emplace(std::string(id), service);
    return true;
}

} // namespace duet
