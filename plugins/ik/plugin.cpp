// The ik plug-in: entry point and registration only.
#include <duet/plugin.h>

#include "service.h"

#include <lua.hpp>

#include <cstdio>

namespace duet::ik {
int open_module(lua_State* L);  // wrap_ik.cpp
}

static const char* const kServices[] = {DUET_IK_LEG_V1, nullptr};

static int init_ik(const duet_host* host, char* error, size_t error_size) {
    if (host->add_service(host, DUET_IK_LEG_V1, duet::ik::leg_service()) != 0) {
        std::snprintf(error, error_size, "service %s is already published by another plug-in", DUET_IK_LEG_V1);
        return 1;
    }
    return 0;
}

static int open_ik(lua_State* L) { return duet::ik::open_module(L); }

DUET_PLUGIN("duet.ik", "0.1.0", "Analytic arm and leg IK; partners' hands joined from the danceplan, blended", "ik",
            kServices, init_ik, nullptr, open_ik);
