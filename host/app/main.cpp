// duet: runs Lua scripts with the duet plug-ins; a REPL when standard input is a terminal.
//
//   duet [options] [script [args...]]
//
// Exit status: 0 success, 1 script error, 2 usage error (after lua.c's conventions).
#include <lua.hpp>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "duet/error.h"
#include "duet/host.h"
#include "duet/lua_host.h"
#include "interrupt.h"
#include "repl.h"

namespace {

const char* const USAGE =
    "usage: duet [options] [script [args...]]\n"
    "  script            run a Lua script; its arguments are in `arg`, as with lua\n"
    "  -                 read the script from standard input\n"
    "  -e CHUNK          run a chunk of Lua (may be repeated)\n"
    "  -i                stay in the REPL after the script or chunks\n"
    "  --plugins         list every plug-in found: id, version, file, description\n"
    "  --plugin-path DIR also look for plug-ins in DIR (repeatable; before DUET_PLUGIN_PATH)\n"
    "  --version         print the version\n"
    "  --help            print this help\n"
    "With no script and no -e, duet starts a REPL when standard input is a terminal and\n"
    "runs standard input as a script otherwise.\n";

struct CommandLine {
    std::vector<std::string> chunks;
    std::vector<std::string> plugin_paths;
    bool interactive = false;
    bool list_plugins = false;
    bool version = false;
    bool help = false;
    int script = 0;  // index of the script in argv, 0 if none
};

// Parses duet's own options; returns false (with a message) on a usage error.
bool parse(int argc, char** argv, CommandLine& cl, std::string& error) {
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&](const char* what) -> const char* {
            if (i + 1 >= argc) {
                error = "'" + a + "' needs " + what;
                return nullptr;
            }
            return argv[++i];
        };
        if (a == "-e") {
            const char* v = value("a chunk of Lua");
            if (!v) return false;
            cl.chunks.push_back(v);
        } else if (a == "--plugin-path") {
            const char* v = value("a folder");
            if (!v) return false;
            cl.plugin_paths.push_back(v);
        } else if (a.rfind("--plugin-path=", 0) == 0) {
            cl.plugin_paths.push_back(a.substr(14));
        } else if (a == "-i") {
            cl.interactive = true;
        } else if (a == "--plugins") {
            cl.list_plugins = true;
        } else if (a == "--version" || a == "-v") {
            cl.version = true;
        } else if (a == "--help" || a == "-h") {
            cl.help = true;
        } else if (a == "--") {
            if (i + 1 < argc) cl.script = i + 1;
            return true;
        } else if (a == "-" || a[0] != '-') {
            cl.script = i;
            return true;
        } else {
            std::string closest = duet::closest_name(a, {"--plugins", "--plugin-path", "--version", "--help"});
            error = "unknown option '" + a + "'" + (closest.empty() ? "" : "; did you mean '" + closest + "'?");
            return false;
        }
    }
    return true;
}

// The global `arg`: arg[0] the script, arg[1..] its arguments, negative indices duet's own.
void set_arg_table(lua_State* L, int argc, char** argv, int script) {
    int first = script ? script : argc;
    lua_createtable(L, argc - first, first + 1);
    for (int i = 0; i < argc; ++i) {
        lua_pushstring(L, argv[i]);
        lua_rawseti(L, -2, i - (script ? script : 0));
    }
    lua_setglobal(L, "arg");
}

int list_plugins(duet::Host& host) {
    int failures = 0;
    for (const auto& r : host.load_all()) {
        if (r.ok()) {
            std::printf("%-16s %-8s %s\n    %s\n", r.id.c_str(), r.version.c_str(), r.file.c_str(), r.description.c_str());
        } else {
            ++failures;
            std::printf("%-16s %-8s %s\n    %s: %s\n", r.id.empty() ? "?" : r.id.c_str(), r.version.c_str(),
                        r.file.c_str(), to_string(r.status), r.error.c_str());
        }
    }
    if (host.plugins().empty()) std::printf("no plug-ins found\n");
    std::printf("searched:");
    for (const auto& d : host.search_dirs()) std::printf(" %s", d.c_str());
    std::printf("\n");
    return failures ? 1 : 0;
}

// Runs what the command line asks for; returns the exit status.
int run(lua_State* L, int argc, char** argv, const CommandLine& cl) {
    set_arg_table(L, argc, argv, cl.script);
    // Ctrl-C stops a running script or chunk with "interrupted!" (exit 1), as in the REPL.
    for (const auto& chunk : cl.chunks)
        if (duet::run_string(L, chunk, "=(command line)", duet::app::call_interruptible) != LUA_OK) return 1;
    if (cl.script) {
        if (duet::run_file(L, argv[cl.script], duet::app::call_interruptible) != LUA_OK) return 1;
    }
    bool ran_something = cl.script || !cl.chunks.empty();
    if (cl.interactive) return duet::app::repl(L);
    if (!ran_something) {
        if (isatty(STDIN_FILENO)) return duet::app::repl(L);
        return duet::run_file(L, "-", duet::app::call_interruptible) == LUA_OK ? 0 : 1;
    }
    return 0;
}

struct Startup {
    int argc;
    char** argv;
    const CommandLine* cl;
    int exit_status;
};

// The script, the chunks and the REPL, called through lua_pcall by main().
int protected_main(lua_State* L) {
    auto& s = *static_cast<Startup*>(lua_touserdata(L, 1));
    lua_settop(L, 0);
    s.exit_status = run(L, s.argc, s.argv, *s.cl);
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    CommandLine cl;
    std::string error;
    if (!parse(argc, argv, cl, error)) {
        std::fprintf(stderr, "duet: %s\n%s", error.c_str(), USAGE);
        return 2;
    }
    if (cl.help) {
        std::fputs(USAGE, stdout);
        return 0;
    }
    if (cl.version) {
        std::printf("duet %s (%s, plug-in ABI %d.%d)\n", DUET_VERSION, LUA_RELEASE, DUET_ABI_MAJOR, DUET_ABI_MINOR);
        return 0;
    }
    duet::Host host(duet::Host::default_search_dirs(cl.plugin_paths));
    lua_State* L = host.lua();
    if (!L) {
        std::fprintf(stderr, "duet: cannot create the Lua state (not enough memory)\n");
        return 1;
    }
    if (cl.list_plugins) return list_plugins(host);

    // Everything that touches the state runs protected, as lua.c's pmain: an error raised
    // outside any chunk (out of memory building `arg`, say) is reported instead of aborting
    // through Lua's panic function.
    Startup startup{argc, argv, &cl, 0};
    lua_pushcfunction(L, protected_main);
    lua_pushlightuserdata(L, &startup);
    int status = lua_pcall(L, 1, 0, 0);
    if (status != LUA_OK) {
        duet::report(L, status);
        return 1;
    }
    return startup.exit_status;
}
