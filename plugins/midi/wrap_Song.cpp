// wrap_Song.cpp: the Lua class duet.Song and midi.load.
//
// Beats are numbered from 1 in Lua: song:time_at_beat(1) is the first beat's time, and
// section.beat, song:beat_at(t) count the same way. Fields (song.duration, song.bpm, ...)
// are read through an __index function that falls back to the methods table.
#include "wrap_midi.h"

#include "song_builder.h"

#include "duet/lua_classes.h"
#include "duet/luax.h"
#include "duet/text.h"

#include <algorithm>
#include <cctype>
#include <cstring>

#include "audio_song.h"

namespace duet::midi {

namespace {

using lua::guard;

const Song& self(lua_State* L) { return *lua::check_object<Song>(L, 1); }

int w_Song_tempo_map(lua_State* L) {
    return guard(L, [&] {
        lua::push_list(L, self(L).tempo_map, [L](const TempoChange& t) {
            lua::push_fields(L, {{"tick", t.tick}, {"time", t.time}, {"bpm", t.bpm}, {"us_per_quarter", t.us_per_quarter}});
        });
        return 1;
    });
}

int w_Song_meters(lua_State* L) {
    return guard(L, [&] {
        lua::push_list(L, self(L).meters, [L](const Meter& m) {
            lua::push_fields(L, {{"tick", m.tick}, {"time", m.time}, {"numerator", m.numerator}, {"denominator", m.denominator}});
        });
        return 1;
    });
}

int w_Song_beats(lua_State* L) {
    return guard(L, [&] {
        lua::push_list(L, self(L).beats, [L](const Beat& b) {
            lua::push_fields(L, {{"time", b.time}, {"tick", b.tick}, {"bar", b.bar}, {"beat", b.beat}});
        });
        return 1;
    });
}

int w_Song_bars(lua_State* L) {
    return guard(L, [&] {
        lua::push_list(L, self(L).bars, [L](const Bar& b) {
            lua::push_fields(L, {{"time", b.time}, {"number", b.number}, {"beats", b.beats}});
        });
        return 1;
    });
}

// A section's beat counts from 1, as every beat in Lua.
int w_Song_sections(lua_State* L) {
    return guard(L, [&] {
        lua::push_list(L, self(L).sections, [L](const Section& sec) {
            lua::push_fields(L, {{"name", sec.name}, {"time", sec.time}, {"beat", sec.beat + 1}});
        });
        return 1;
    });
}

int w_Song_warnings(lua_State* L) {
    return guard(L, [&] {
        lua::push_strings(L, self(L).warnings);
        return 1;
    });
}

int w_Song_time_at_beat(lua_State* L) {
    return guard(L, [&] {
        const Song& s = self(L);
        lua_pushnumber(L, s.time_at_beat(lua::check_number(L, 2) - 1));
        return 1;
    });
}

int w_Song_beat_at(lua_State* L) {
    return guard(L, [&] {
        const Song& s = self(L);
        lua_pushnumber(L, s.beat_at(lua::check_number(L, 2)) + 1);
        return 1;
    });
}

// Fields first, then the methods table (upvalue 1).
int w_Song_index(lua_State* L) {
    return guard(L, [&] {
        const Song& s = self(L);
        const char* key = lua_tostring(L, 2);
        if (lua_type(L, 2) == LUA_TSTRING) {
            if (!std::strcmp(key, "duration")) return lua_pushnumber(L, s.duration), 1;
            if (!std::strcmp(key, "bpm")) return lua_pushnumber(L, s.bpm()), 1;
            if (!std::strcmp(key, "format")) return lua_pushinteger(L, s.format), 1;
            if (!std::strcmp(key, "ppq")) return lua_pushinteger(L, s.ppq), 1;
            if (!std::strcmp(key, "tracks")) return lua_pushinteger(L, s.tracks), 1;
            if (!std::strcmp(key, "path")) return lua_pushlstring(L, s.path.data(), s.path.size()), 1;
            if (!std::strcmp(key, "source")) return lua_pushlstring(L, s.source.data(), s.source.size()), 1;
            if (!std::strcmp(key, "smpte_fps")) return lua_pushnumber(L, s.smpte_fps), 1;
            if (!std::strcmp(key, "beat_count")) return lua_pushinteger(L, lua_Integer(s.beats.size())), 1;
            if (!std::strcmp(key, "downbeats_known")) return lua_pushboolean(L, s.downbeats_known), 1;
            if (!std::strcmp(key, "heard_bpm")) {  // nil for MIDI, and for silent audio
                if (s.heard_bpm > 0) lua_pushnumber(L, s.heard_bpm); else lua_pushnil(L);
                return 1;
            }
        }
        lua_pushvalue(L, 2);
        lua_rawget(L, lua_upvalueindex(1));
        return 1;
    });
}

int w_Song_tostring(lua_State* L) {
    return guard(L, [&] {
        const Song& s = self(L);
        const Meter m = s.meters.empty() ? Meter{} : s.meters.front();
        lua_pushfstring(L, "duet.Song: %s, %d beats, %f bpm, %d/%d, %f s", s.path.empty() ? "(in memory)" : s.path.c_str(),
                        int(s.beats.size()), s.bpm(), m.numerator, m.denominator, s.duration);
        return 1;
    });
}

const luaL_Reg kMethods[] = {
    {"tempo_map", w_Song_tempo_map}, {"meters", w_Song_meters},         {"beats", w_Song_beats},
    {"bars", w_Song_bars},           {"sections", w_Song_sections},     {"warnings", w_Song_warnings},
    {"time_at_beat", w_Song_time_at_beat}, {"beat_at", w_Song_beat_at}, {nullptr, nullptr},
};

const luaL_Reg kMetamethods[] = {{"__tostring", w_Song_tostring}, {nullptr, nullptr}};

bool is_audio_path(const std::string& path) {
    const std::string ext = extension_of(path);
    return ext == "wav" || ext == "flac" || ext == "ogg" || ext == "mp3";
}

} // namespace

void define_song_class(lua_State* L) {
    lua::define_class<Song>(L, kMethods, kMetamethods);
    luaL_getmetatable(L, lua::class_name<Song>);
    lua_getfield(L, -1, "__index");
    lua_pushcclosure(L, w_Song_index, 1);
    lua_setfield(L, -2, "__index");
    lua_pop(L, 1);
}

void push_song(lua_State* L, std::shared_ptr<Song> song) { lua::push_object(L, std::move(song)); }

// midi.load(path [, {beat = "quarter"}]); audio files take the beat tracker's options instead.
int w_load(lua_State* L) {
    return guard(L, [&] {
        std::string path = lua::check_string(L, 1);
        const bool has_options = !lua_isnoneornil(L, 2);
        if (is_audio_path(path)) {
            AudioOptions audio;
            if (has_options) {
                lua::Options o(L, 2, "midi.load", {"min_bpm", "max_bpm", "beats_per_bar", "follow_tempo"});
                audio.min_bpm = o.number("min_bpm", audio.min_bpm);
                audio.max_bpm = o.number("max_bpm", audio.max_bpm);
                audio.beats_per_bar = int(o.integer("beats_per_bar", audio.beats_per_bar));
                audio.follow_tempo = o.boolean("follow_tempo", audio.follow_tempo);
            }
            push_song(L, std::make_shared<Song>(load_audio_song(path, audio)));
            return 1;
        }
        SongOptions options;
        if (has_options) {
            lua::Options o(L, 2, "midi.load", {"beat"});
            if (o.has("beat")) {
                std::string name = o.string("beat", "quarter");
                try {
                    options.beat = beat_unit(name);
                } catch (const Error& e) {
                    throw lua::ArgError(std::string("midi.load: option 'beat': ") + e.what());
                }
            }
        }
        push_song(L, std::make_shared<Song>(load_song(path, options)));
        return 1;
    });
}

} // namespace duet::midi
