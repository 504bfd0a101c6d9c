// footplan_csv.h: one dancer's footplan as a plain, documented CSV file, and back.
//
//   # duet footplan 1
//   # A StepSpace footplan: one row per footstep, in time order. World frame: Y up, x and z on
//   # the floor in cm, yaw in degrees about +Y (counter-clockwise seen from above; a yaw of 0
//   # faces +X, 90 faces -Z). Times in seconds from the start of the song.
//   # Columns: beat = 1-based song beat of the touch-down (0: none); move = the danceplan move;
//   # foot = the active foot (left|right); start, lift_off, touch_down, end = the step's
//   # stance, swing, stance; f0 = active foot before, f1 = after, sup = the support foot.
//   # dancer: leader
//   # duration: 180.000000
//   # left: 0.000000, -10.000000, 0.000000      (x, z, yaw of the left foot at time 0)
//   # right: 0.000000, 10.000000, 0.000000
//   beat,move,foot,start,lift_off,touch_down,end,f0_x,f0_z,f0_yaw,f1_x,f1_z,f1_yaw,sup_x,sup_z,sup_yaw
//   1,Mambo,left,0.000000,...
//
// The first line and the "dancer", "duration", "left" and "right" comments are required;
// other comment lines are ignored. Numbers are written with 6 decimals (no locale). A move name
// holding a comma or a quote is quoted as in RFC 4180. The reader refuses anything else with a
// duet::Error naming the file, the line and the field.
#pragma once

#include "duet/footplan.h"

#include <string>
#include <string_view>

namespace duet::stepspace {

std::string format_footplan_csv(const DancerFootplan& plan);
void write_footplan_csv(const std::string& path, const DancerFootplan& plan);  // atomically

DancerFootplan parse_footplan_csv(std::string_view text, const std::string& name);
DancerFootplan read_footplan_csv(const std::string& path);

} // namespace duet::stepspace
