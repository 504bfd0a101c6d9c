// The REPL: like lua's — `return <line>` first, continued input for incomplete chunks,
// errors printed and the loop goes on, Ctrl-C interrupts the running chunk (interrupt.h), Tab
// completes names (completion.h), history in ~/.duet_history. Line editing comes from
// libedit's readline-compatible interface (GNU readline is GPL; duet is MIT).
#include "repl.h"

#include <lua.hpp>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <editline/readline.h>

#include "completion.h"
#include "duet/lua_host.h"
#include "interrupt.h"

namespace duet::app {
namespace {

const char* const PROMPT = "> ";
const char* const PROMPT2 = ">> ";

std::string history_file() {
    const char* home = std::getenv("HOME");
    return home ? std::string(home) + "/.duet_history" : std::string();
}

// One line of input without its newline; false at end of input.
bool read_line(const char* prompt, std::string& line) {
    if (isatty(STDIN_FILENO)) {
        char* text = readline(prompt);
        if (!text) return false;
        line = text;
        std::free(text);
        return true;
    }
    std::fputs(prompt, stdout);
    std::fflush(stdout);
    line.clear();
    int c;
    while ((c = std::fgetc(stdin)) != EOF && c != '\n') line += char(c);
    return !(c == EOF && line.empty());
}

// True when the status is a syntax error that only more input can fix (lua.c's incomplete()).
bool incomplete(lua_State* L, int status) {
    if (status != LUA_ERRSYNTAX) return false;
    size_t n = 0;
    const char* msg = lua_tolstring(L, -1, &n);
    const char mark[] = "<eof>";
    size_t m = sizeof mark - 1;
    if (n >= m && std::strcmp(msg + n - m, mark) == 0) {
        lua_pop(L, 1);
        return true;
    }
    return false;
}

// Compiles one chunk from the input, asking for more lines while it is incomplete.
// Pushes the function (or an error message); returns the status, or -1 at end of input.
int load_chunk(lua_State* L, std::string& entered) {
    std::string line;
    if (!read_line(PROMPT, line)) return -1;
    std::string with_return = "return " + line;
    if (luaL_loadbuffer(L, with_return.data(), with_return.size(), "=stdin") == LUA_OK) {
        entered = line;
        return LUA_OK;
    }
    lua_pop(L, 1);
    std::string chunk = line;
    for (;;) {
        int status = luaL_loadbuffer(L, chunk.data(), chunk.size(), "=stdin");
        if (!incomplete(L, status)) {
            entered = chunk;
            return status;
        }
        if (!read_line(PROMPT2, line)) {
            entered = chunk;
            luaL_loadbuffer(L, chunk.data(), chunk.size(), "=stdin");  // report the real error
            return LUA_ERRSYNTAX;
        }
        chunk += "\n" + line;
    }
}

// Prints the values on the stack with the global print.
void print_results(lua_State* L) {
    int n = lua_gettop(L);
    if (n == 0) return;
    lua_getglobal(L, "print");
    lua_insert(L, 1);
    if (lua_pcall(L, n, 0, 0) != LUA_OK) report(L, LUA_ERRRUN);
}

} // namespace

int repl(lua_State* L) {
    std::string history = history_file();
    bool tty = isatty(STDIN_FILENO);
    if (tty) {
        using_history();
        install_completion(L);
        if (!history.empty()) read_history(history.c_str());
    }
    for (;;) {
        lua_settop(L, 0);
        std::string entered;
        int status = load_chunk(L, entered);
        if (status == -1) break;
        if (tty && !entered.empty()) {
            add_history(entered.c_str());
            if (!history.empty()) write_history(history.c_str());
        }
        if (status == LUA_OK) status = call_interruptible(L, 0, LUA_MULTRET);
        if (status == LUA_OK)
            print_results(L);
        else
            report(L, status);
    }
    lua_settop(L, 0);
    std::fputs("\n", stdout);
    std::fflush(stdout);
    return 0;
}

} // namespace duet::app
