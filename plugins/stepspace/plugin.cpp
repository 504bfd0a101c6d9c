// The stepspace plug-in: entry point and registration only.
#include "wrap_stepspace.h"

#include <duet/plugin.h>

DUET_PLUGIN("duet.stepspace", "0.1.0", "Motion files, footstep detection, the step database and step synthesis",
            "stepspace", nullptr, nullptr, nullptr, duet::stepspace::open_module);
