// wrap_MidiWriter.cpp: the Lua class duet.MidiWriter and midi.new.
//
// Tracks and channels are numbered from 1 in Lua, as people count them (track 1 is the first
// track of the file, where tempo, meters and markers go by default; channel 10 is GM drums).
// Ticks, keys, velocities and program numbers are the MIDI values (0-based).
#include "wrap_midi.h"

#include "midi_writer.h"
#include "song_builder.h"

#include "duet/luax.h"

namespace duet::midi {

namespace {

using lua::guard;

MidiWriter& self(lua_State* L) { return *lua::check_object<MidiWriter>(L, 1); }

int check_int(lua_State* L, int arg) {
    long long v = lua::check_integer(L, arg);
    if (v < -(1LL << 30) || v > (1LL << 30)) lua::arg_error(L, arg, "integer out of range");
    return int(v);
}
// A 1-based track number, as a 0-based index.
int track_arg(lua_State* L, int arg) {
    int track = check_int(L, arg);
    if (track < 1) lua::arg_error(L, arg, "track number 1 or more expected, got " + std::to_string(track));
    return track - 1;
}
// A channel 1-16, as 0-15.
int channel_arg(lua_State* L, int arg) {
    int channel = check_int(L, arg);
    if (channel < 1 || channel > 16) lua::arg_error(L, arg, "channel 1 to 16 expected, got " + std::to_string(channel));
    return channel - 1;
}
int opt_track(lua_State* L, int arg) { return lua_isnoneornil(L, arg) ? 0 : track_arg(L, arg); }

int w_MidiWriter_tempo(lua_State* L) {
    return guard(L, [&] {
        self(L).tempo(lua::check_integer(L, 2), lua::check_number(L, 3), opt_track(L, 4));
        return 0;
    });
}

int w_MidiWriter_meter(lua_State* L) {
    return guard(L, [&] {
        self(L).meter(lua::check_integer(L, 2), check_int(L, 3), check_int(L, 4), opt_track(L, 5));
        return 0;
    });
}

int w_MidiWriter_marker(lua_State* L) {
    return guard(L, [&] {
        self(L).marker(lua::check_integer(L, 2), lua::check_string(L, 3), opt_track(L, 4));
        return 0;
    });
}

int w_MidiWriter_cue(lua_State* L) {
    return guard(L, [&] {
        self(L).cue_point(lua::check_integer(L, 2), lua::check_string(L, 3), opt_track(L, 4));
        return 0;
    });
}

int w_MidiWriter_track_name(lua_State* L) {
    return guard(L, [&] {
        self(L).track_name(track_arg(L, 2), lua::check_string(L, 3));
        return 0;
    });
}

// s:note(track, channel, tick, duration_ticks, key, velocity)
int w_MidiWriter_note(lua_State* L) {
    return guard(L, [&] {
        self(L).note(track_arg(L, 2), channel_arg(L, 3), lua::check_integer(L, 4), lua::check_integer(L, 5),
                     check_int(L, 6), check_int(L, 7));
        return 0;
    });
}

// s:program(track, channel, tick, program 0-127)
int w_MidiWriter_program(lua_State* L) {
    return guard(L, [&] {
        self(L).program(track_arg(L, 2), channel_arg(L, 3), lua::check_integer(L, 4), check_int(L, 5));
        return 0;
    });
}

// s:control(track, channel, tick, controller, value)
int w_MidiWriter_control(lua_State* L) {
    return guard(L, [&] {
        self(L).control(track_arg(L, 2), channel_arg(L, 3), lua::check_integer(L, 4), check_int(L, 5), check_int(L, 6));
        return 0;
    });
}

// s:finish(track, tick): the track lasts at least to `tick`.
int w_MidiWriter_finish(lua_State* L) {
    return guard(L, [&] {
        self(L).end_at(track_arg(L, 2), lua::check_integer(L, 3));
        return 0;
    });
}

int w_MidiWriter_save(lua_State* L) {
    return guard(L, [&] {
        self(L).save(lua::check_string(L, 2));
        return 0;
    });
}

int w_MidiWriter_bytes(lua_State* L) {
    return guard(L, [&] {
        std::string b = self(L).bytes();
        lua_pushlstring(L, b.data(), b.size());
        return 1;
    });
}

// s:song([{beat = ...}]): what midi.load would give for the saved file, without a file.
int w_MidiWriter_song(lua_State* L) {
    return guard(L, [&] {
        MidiWriter& w = self(L);
        SongOptions options;
        if (!lua_isnoneornil(L, 2)) {
            lua::Options o(L, 2, "MidiWriter:song", {"beat"});
            if (o.has("beat")) options.beat = beat_unit(o.string("beat", "quarter"));
        }
        push_song(L, std::make_shared<Song>(build_song(read_midi(w.bytes(), "(midi.new)"), options)));
        return 1;
    });
}

const luaL_Reg kMethods[] = {
    {"tempo", w_MidiWriter_tempo},     {"meter", w_MidiWriter_meter},     {"marker", w_MidiWriter_marker},
    {"cue", w_MidiWriter_cue},         {"track_name", w_MidiWriter_track_name}, {"note", w_MidiWriter_note},
    {"program", w_MidiWriter_program}, {"control", w_MidiWriter_control}, {"finish", w_MidiWriter_finish},
    {"save", w_MidiWriter_save},       {"bytes", w_MidiWriter_bytes},     {"song", w_MidiWriter_song},
    {nullptr, nullptr},
};

} // namespace

void define_writer_class(lua_State* L) { lua::define_class<MidiWriter>(L, kMethods); }

int w_new(lua_State* L) {
    return guard(L, [&] {
        int ppq = 480, format = 1, fps = 0, ticks_per_frame = 0;
        if (!lua_isnoneornil(L, 1)) {
            lua::Options o(L, 1, "midi.new", {"ppq", "format", "smpte_fps", "ticks_per_frame"});
            ppq = int(o.integer("ppq", 480));
            format = int(o.integer("format", 1));
            fps = int(o.integer("smpte_fps", 0));
            ticks_per_frame = int(o.integer("ticks_per_frame", 0));
            if (o.has("ppq") && o.has("smpte_fps")) throw lua::ArgError("midi.new: give either ppq or smpte_fps, not both");
        }
        auto writer = fps ? std::make_shared<MidiWriter>(MidiWriter::smpte(fps, ticks_per_frame ? ticks_per_frame : 40, format))
                          : std::make_shared<MidiWriter>(ppq, format);
        lua::push_object(L, std::move(writer));
        return 1;
    });
}

} // namespace duet::midi
