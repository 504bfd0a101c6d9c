// bad_inputs.h: what loading one file of the bad-input corpus (tests/fixtures/bad) reports.
//
// The corpus convention, shared by every kind:
//   tests/fixtures/bad/<kind>/<name>.<ext>  the input (midi: .mid, xml: .xml, bvh: .bvh)
//   tests/fixtures/bad/<kind>/<name>.expected
//       one line per message the input must produce, "error: <message>" or "warning: <message>",
//       each the complete text exactly as printed when the input is loaded by its path relative
//       to the source folder ("error: tests/fixtures/bad/bvh/short_row.bvh:20: frame 2 ...").
//       Every line must be produced exactly; with warning lines only, loading must not fail.
// Other files in a kind's folder (a generator script, README) are not inputs.
// xml inputs are chosen by name: rules_* (read, then linted against the thesis' salsa moves,
// tests/fixtures/salsa_thesis/moves.xml), moves_* (linted against its rules.xml), plan_*
// (checked against both).
// tests/fixtures/bad/lua holds Lua option-table cases, run by tests/lua/reliability_bad_lua.lua.
#pragma once

#include <string>
#include <vector>

namespace duet::reliability {

// The input extension of a corpus kind ("midi" -> ".mid"), or "" for a kind this test does not
// load (an unknown kind is a mistake in the corpus).
std::string input_extension(const std::string& kind);

// The kinds whose loaders are built into this test (a plug-in left out of DUET_PLUGINS is not).
bool kind_built(const std::string& kind);

// Loads `path` (relative to the source folder) as `kind` and returns every message, each as
// "error: ..." or "warning: ...". A thrown duet::Error is one "error: " line.
std::vector<std::string> load_messages(const std::string& kind, const std::string& path);

} // namespace duet::reliability
