// duet/lua_classes.h: the Lua class names of the vocabulary types, defined once (duet/luax.h's
// class_name<T>). Every plug-in that pushes or checks one of these includes this header, so a
// Song made by the midi plug-in is the same duet.Song to the danceplan, stepspace, ik and viewer
// plug-ins. A plug-in's own types (duet.Rules, duet.StepDatabase, ...) are named in its
// wrap_<plugin>.h.
#pragma once

#include "duet/danceplan.h"
#include "duet/footplan.h"
#include "duet/luax.h"
#include "duet/motion.h"
#include "duet/song.h"

namespace duet::lua {

template <> inline constexpr const char* class_name<Song> = "duet.Song";
template <> inline constexpr const char* class_name<DancePlan> = "duet.DancePlan";
template <> inline constexpr const char* class_name<DancerFootplan> = "duet.Footplan";  // one dancer's footplan
template <> inline constexpr const char* class_name<Motion> = "duet.Motion";

} // namespace duet::lua
