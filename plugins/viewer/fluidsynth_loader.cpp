// fluidsynth_loader.cpp: libfluidsynth, opened only when the viewer first makes a sound.
//
// libfluidsynth brings in about 70 libraries (PulseAudio, PipeWire, JACK, SDL, ...) whose
// loading took 19 ms: most of duet's start-up with every plug-in loaded. So the viewer does
// not link it; these definitions of the FluidSynth functions it uses open the library on the
// first call and forward to it. The signatures come from <fluidsynth.h>, so the compiler
// checks every one. Without the library, the first call throws a duet::Error saying so.
#include <dlfcn.h>
#include <fluidsynth.h>

#include <mutex>
#include <string>

#include "duet/error.h"

namespace duet::viewer {
namespace {

void* library() {
    static void* handle = nullptr;
    static std::once_flag once;
    std::call_once(once, [] {
        for (const char* name : {"libfluidsynth.so.3", "libfluidsynth.so"}) {
            handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
            if (handle) break;
        }
    });
    if (!handle) throw Error("cannot load libfluidsynth.so.3 (install Debian's libfluidsynth3): no music");
    return handle;
}

template <class F>
F* symbol(const char* name) {
    void* f = dlsym(library(), name);
    if (!f) throw Error(std::string("libfluidsynth has no ") + name);
    return reinterpret_cast<F*>(f);
}

} // namespace
} // namespace duet::viewer

// Each forwarder resolves its symbol once and calls it.
#define DUET_FLUID(ret, name, params, args)                                           \
    extern "C" ret name params {                                                      \
        static auto* f = duet::viewer::symbol<decltype(name)>(#name);                 \
        return f args;                                                                \
    }

DUET_FLUID(fluid_settings_t*, new_fluid_settings, (void), ())
DUET_FLUID(void, delete_fluid_settings, (fluid_settings_t * s), (s))
DUET_FLUID(int, fluid_settings_setint, (fluid_settings_t * s, const char* n, int v), (s, n, v))
DUET_FLUID(int, fluid_settings_setstr, (fluid_settings_t * s, const char* n, const char* v), (s, n, v))
DUET_FLUID(int, fluid_settings_setnum, (fluid_settings_t * s, const char* n, double v), (s, n, v))
DUET_FLUID(fluid_log_function_t, fluid_set_log_function, (int level, fluid_log_function_t fun, void* data),
           (level, fun, data))
DUET_FLUID(fluid_synth_t*, new_fluid_synth, (fluid_settings_t * s), (s))
DUET_FLUID(void, delete_fluid_synth, (fluid_synth_t * s), (s))
DUET_FLUID(int, fluid_synth_sfload, (fluid_synth_t * s, const char* file, int reset), (s, file, reset))
DUET_FLUID(int, fluid_synth_all_notes_off, (fluid_synth_t * s, int chan), (s, chan))
DUET_FLUID(fluid_player_t*, new_fluid_player, (fluid_synth_t * s), (s))
DUET_FLUID(void, delete_fluid_player, (fluid_player_t * p), (p))
DUET_FLUID(int, fluid_player_add, (fluid_player_t * p, const char* midifile), (p, midifile))
DUET_FLUID(int, fluid_player_play, (fluid_player_t * p), (p))
DUET_FLUID(int, fluid_player_stop, (fluid_player_t * p), (p))
DUET_FLUID(int, fluid_player_seek, (fluid_player_t * p, int ticks), (p, ticks))
DUET_FLUID(int, fluid_player_set_tempo, (fluid_player_t * p, int type, double tempo), (p, type, tempo))
DUET_FLUID(int, fluid_player_get_status, (fluid_player_t * p), (p))
DUET_FLUID(int, fluid_player_get_current_tick, (fluid_player_t * p), (p))
DUET_FLUID(fluid_file_renderer_t*, new_fluid_file_renderer, (fluid_synth_t * s), (s))
DUET_FLUID(void, delete_fluid_file_renderer, (fluid_file_renderer_t * r), (r))
DUET_FLUID(int, fluid_file_renderer_process_block, (fluid_file_renderer_t * r), (r))
DUET_FLUID(fluid_audio_driver_t*, new_fluid_audio_driver, (fluid_settings_t * s, fluid_synth_t* synth), (s, synth))
DUET_FLUID(fluid_audio_driver_t*, new_fluid_audio_driver2, (fluid_settings_t * s, fluid_audio_func_t func, void* data),
           (s, func, data))
DUET_FLUID(void, delete_fluid_audio_driver, (fluid_audio_driver_t * d), (d))
