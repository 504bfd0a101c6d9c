// plan_xml.h: the danceplan file (<DancePlan>, thesis appendix 9.1) — reading and writing.
//
// The appendix's elements and attributes, in its order, written in its layout (one element a
// line, no indentation, "<?xml version="1.0" ?>", " />"), so the appendix plan itself comes
// back byte for byte. Extension attributes, each written only when it has a value, and never
// changing what the appendix's mean:
//   <DancePlan ... Seed="7" Song="path" StillBeats="3">   generator seed, song, undanced beats
//   <LeaderStep ... IK="n" IKTarget="t" Time="s">          leader hand IK, IK target, beat time
//   <PartnerStep ... IKTarget="t" MoveBeat="n">            IK target, partner's own move beat
// Extension elements for beats the appendix cannot express:
//   <PartnerStep DanceBeat=.. ParentMove=.. MoveBeat=.. Foot X Z Rot IK [IKTarget] [Time] />
//       at the top level: a partner step on a beat without a leader step
//   <EmptyBeat DanceBeat=.. [Time=..] />: a beat with neither
// IK codes: 0 none, 1 both hands, 2 left, 3 right (duet/danceplan.h). The IK target is
// "Opposite" unless IKTarget says otherwise.
#pragma once

#include <string>
#include <string_view>

#include "duet/danceplan.h"

namespace duet::danceplan {

// Reads a plan from its bytes; `path` names it in messages. Hand-written plans need not follow
// any rules; only the format is checked (DanceBeat increasing, Foot 0..2, numbers, ...).
// Files in save_plan's layout are read by scan_plan (plan_scan.h), the rest by parse_plan.
DancePlan load_plan(std::string_view bytes, const std::string& path);
// The tinyxml2 reader alone: any layout, and the messages of tests/fixtures/bad/xml.
DancePlan parse_plan(std::string_view bytes, const std::string& path);

// The file's bytes. load_plan(save_plan(p)) == p for every plan.
std::string save_plan(const DancePlan& plan);

} // namespace duet::danceplan
