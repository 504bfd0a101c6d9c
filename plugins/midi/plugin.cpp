// plugin.cpp: the midi plug-in's entry point and registration only.
#include "wrap_midi.h"

#include "duet/plugin.h"

DUET_PLUGIN("duet.midi", "1.0.0", "Standard MIDI Files: tempo map, meters, beat grid, sections; and a writer",
            "midi", nullptr, nullptr, nullptr, duet::midi::open_module);
