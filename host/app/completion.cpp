// Tab completion for the REPL, through libedit's readline-compatible hook
// (rl_attempted_completion_function), the same interface host/app/repl.cpp reads lines with.
#include "completion.h"

#include <lua.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <set>

#include <editline/readline.h>

namespace duet::app {
namespace {

// How deep __index tables are followed (class hierarchies are shallow; a cycle must end).
constexpr int kMaxIndexDepth = 8;

bool is_identifier(const char* s) {
    if (!(std::isalpha(static_cast<unsigned char>(*s)) || *s == '_')) return false;
    for (; *s; ++s)
        if (!(std::isalnum(static_cast<unsigned char>(*s)) || *s == '_')) return false;
    return true;
}

// Pushes the table that the value at `idx`'s metatable's __index reads, or returns false
// (pushing nothing): __index itself when a table, or, when a function, its first upvalue if that
// is a table, which is how duet classes with fields keep their methods (song.duration beside
// song:time_at_beat, plugins/midi/wrap_Song.cpp define_song_class).
bool push_index_table(lua_State* L, int idx) {
    if (!lua_getmetatable(L, idx)) return false;
    lua_pushliteral(L, "__index");
    lua_rawget(L, -2);
    lua_remove(L, -2);
    if (lua_type(L, -1) == LUA_TFUNCTION && lua_getupvalue(L, -1, 1)) lua_remove(L, -2);
    if (lua_type(L, -1) == LUA_TTABLE) return true;
    lua_pop(L, 1);
    return false;
}

// Pushes value[name] without running any Lua code (raw reads, then __index tables); nil if absent.
void push_field(lua_State* L, int idx, const std::string& name, int depth = 0) {
    idx = lua_absindex(L, idx);
    if (lua_type(L, idx) == LUA_TTABLE) {
        lua_pushlstring(L, name.data(), name.size());
        if (lua_rawget(L, idx) != LUA_TNIL) return;
        lua_pop(L, 1);
    }
    if (depth < kMaxIndexDepth && push_index_table(L, idx)) {
        push_field(L, -1, name, depth + 1);
        lua_remove(L, -2);
        return;
    }
    lua_pushnil(L);
}

// Adds the identifier keys of the value at `idx` (its own when a table, then its __index
// tables') that start with `partial`; with `methods`, only those holding functions.
void add_keys(lua_State* L, int idx, const std::string& partial, bool methods, std::set<std::string>& out, int depth = 0) {
    idx = lua_absindex(L, idx);
    if (lua_type(L, idx) == LUA_TTABLE) {
        lua_pushnil(L);
        while (lua_next(L, idx) != 0) {
            if (lua_type(L, -2) == LUA_TSTRING && (!methods || lua_isfunction(L, -1))) {
                const char* key = lua_tostring(L, -2);
                if (std::strncmp(key, partial.c_str(), partial.size()) == 0 && is_identifier(key)) out.insert(key);
            }
            lua_pop(L, 1);
        }
    }
    if (depth < kMaxIndexDepth && push_index_table(L, idx)) {
        add_keys(L, -1, partial, methods, out, depth + 1);
        lua_pop(L, 1);
    }
}

lua_State* completion_state = nullptr;  // the REPL's state, for libedit's C callbacks
std::vector<std::string> pending;      // the matches rl_completion_matches is collecting

char* next_match(const char*, int state) {
    static size_t next = 0;
    if (state == 0) next = 0;
    return next < pending.size() ? strdup(pending[next++].c_str()) : nullptr;
}

char** complete(const char* text, int, int) {
    rl_attempted_completion_over = 1;  // never fall back to file names: this is Lua
    pending = completions(completion_state, text);
    if (pending.empty()) return nullptr;
    return rl_completion_matches(text, next_match);
}

} // namespace

std::vector<std::string> completions(lua_State* L, const std::string& expression) {
    // ".b" is the end of "a[1].b" or "f().b": a value no name path reaches, so nothing to offer.
    if (!expression.empty() && (expression[0] == '.' || expression[0] == ':')) return {};
    size_t cut = expression.find_last_of(".:");
    std::string partial = cut == std::string::npos ? expression : expression.substr(cut + 1);
    std::string head = cut == std::string::npos ? std::string() : expression.substr(0, cut + 1);
    bool method = cut != std::string::npos && expression[cut] == ':';

    int top = lua_gettop(L);
    if (!lua_checkstack(L, 4 * kMaxIndexDepth + 8)) return {};
    lua_pushglobaltable(L);
    // Walk the names before the last separator: "a.b:c" looks in a.b.
    size_t start = 0;
    while (cut != std::string::npos && start < cut) {
        size_t end = expression.find_first_of(".:", start);
        push_field(L, -1, expression.substr(start, end - start));
        lua_remove(L, -2);
        if (lua_isnil(L, -1)) break;
        start = end + 1;
    }
    std::set<std::string> names;
    if (!lua_isnil(L, -1)) add_keys(L, -1, partial, method, names);
    lua_settop(L, top);

    std::vector<std::string> result;
    for (const auto& n : names) result.push_back(head + n + (method ? "(" : ""));
    return result;
}

void install_completion(lua_State* L) {
    completion_state = L;
    rl_attempted_completion_function = complete;
    // Words run over '.' and ':' so that the hook sees the whole "song:ti"; everything that
    // cannot be part of a Lua name path breaks them.
    rl_basic_word_break_characters = " \t\n\"'`@$><=;|&{}()[]+-*/%^~#,";
    rl_completion_append_character = '\0';  // "string.format" may be followed by "(" or not
}

} // namespace duet::app
