// plan_scan.h: the fast way into a danceplan file — a plain scanner for the layout save_plan
// writes (one element a line, `name="value"` attributes, no entities, no comments).
//
// Why: tinyxml2 builds a node and an attribute object for everything it reads, which costs
// several times the reading itself on a long song's plan (tests/bench/danceplan). The scanner
// reads the same files into the same plan, or gives up: it never reports a problem. Anything
// it does not recognise, valid or not, goes to the tinyxml2 reader (load_plan), which accepts
// or names what is wrong with exactly the messages it always had.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "duet/danceplan.h"

namespace duet::danceplan {

// The plan in `bytes` when they are in save_plan's layout and valid, with the same beats,
// line numbers and source as load_plan gives; nullopt otherwise (then load_plan decides).
std::optional<DancePlan> scan_plan(std::string_view bytes, const std::string& path);

} // namespace duet::danceplan
