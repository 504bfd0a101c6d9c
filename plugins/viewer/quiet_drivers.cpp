// quiet_drivers.cpp: the audio drivers' own messages off standard error (unless DUET_LOG=debug).
//
// Without a sound card, FluidSynth's ALSA driver makes libasound print eight "ALSA lib ..."
// lines through its default error handler before the driver fails; the viewer then says once
// itself that it runs silent (audio.cpp, audio_file.cpp). libasound's documented hook for this
// is snd_lib_error_set_handler. It is set through dlopen(RTLD_NOLOAD), which finds the copy
// libfluidsynth already brought in and never loads ALSA itself, so the viewer neither links
// libasound nor needs its headers (fluidsynth_loader.cpp keeps libfluidsynth out of start-up
// the same way). Redirecting file descriptor 2 around driver creation would also work, but it
// is process-wide: it would swallow whatever another thread writes meanwhile, and miss what the
// driver's own thread prints later. The handler affects ALSA's messages only, for good.
#include "audio.h"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>

namespace duet::viewer {
namespace {

// libasound's snd_lib_error_handler_t (<alsa/error.h>), declared here so as not to need the headers.
using AlsaErrorHandler = void (*)(const char* file, int line, const char* function, int err, const char* fmt, ...);
using AlsaSetHandler = int (*)(AlsaErrorHandler);

void drop_alsa_message(const char*, int, const char*, int, const char*, ...) {}

} // namespace

bool audio_debug() {
    // The host's log level comes from the same variable (host/core/host.cpp, Host::Host).
    const char* level = std::getenv("DUET_LOG");
    return level && std::strcmp(level, "debug") == 0;
}

void quiet_audio_drivers() {
    if (audio_debug()) return;
    for (const char* name : {"libasound.so.2", "libasound.so"}) {
        void* alsa = dlopen(name, RTLD_LAZY | RTLD_NOLOAD);
        if (!alsa) continue;
        if (auto set = reinterpret_cast<AlsaSetHandler>(dlsym(alsa, "snd_lib_error_set_handler"))) set(drop_alsa_message);
        dlclose(alsa);  // drops only the reference RTLD_NOLOAD took; libfluidsynth's stays
        return;
    }
}

} // namespace duet::viewer
