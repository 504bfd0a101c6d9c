// The loaders each kind of bad input goes through (bad_inputs.h). Each is the path a user's
// file takes: read_file, then the plug-in's reader, then what the plug-in runs on the result.
#include "bad_inputs.h"

#include "duet/error.h"
#include "duet/files.h"

#ifdef DUET_HAVE_MIDI
#include "song_builder.h"
#endif
#ifdef DUET_HAVE_DANCEPLAN
#include "check.h"
#include "model.h"
#include "moves.h"
#include "plan_xml.h"
#include "rules.h"
#endif
#ifdef DUET_HAVE_BVH
#include "duet/bvh.h"
#endif

#include <filesystem>

namespace duet::reliability {
namespace {

using Messages = std::vector<std::string>;

#ifdef DUET_HAVE_MIDI
Messages load_midi(const std::string& path) {
    Messages out;
    for (const std::string& w : midi::load_song(path).warnings) out.push_back("warning: " + w);
    return out;
}
#endif

#ifdef DUET_HAVE_DANCEPLAN
// The thesis' salsa set, frozen: what a broken rules file is linted against, and the other way
// round (media/salsa grows; the corpus's expectations should not change with it).
const char* const kSalsaRules = "tests/fixtures/salsa_thesis/rules.xml";
const char* const kSalsaMoves = "tests/fixtures/salsa_thesis/moves.xml";

danceplan::Rules rules_at(const std::string& path) { return danceplan::load_rules(read_file(path), path); }
danceplan::MoveSet moves_at(const std::string& path) { return danceplan::load_moves(read_file(path), path); }

Messages load_xml(const std::string& path) {
    using namespace duet::danceplan;
    const std::string name = std::filesystem::path(path).filename().string();
    std::vector<Problem> problems;
    if (name.rfind("rules_", 0) == 0) {
        problems = lint(rules_at(path), moves_at(kSalsaMoves));
    } else if (name.rfind("moves_", 0) == 0) {
        problems = lint(rules_at(kSalsaRules), moves_at(path));
    } else if (name.rfind("plan_", 0) == 0) {
        DancePlan plan = load_plan(read_file(path), path);
        problems = check_plan(plan, rules_at(kSalsaRules), moves_at(kSalsaMoves));
    } else {
        throw std::logic_error(path + ": an xml input's name starts with rules_, moves_ or plan_");
    }
    Messages out;
    for (const Problem& p : problems) out.push_back((p.error() ? "error: " : "warning: ") + p.message);
    return out;
}
#endif

#ifdef DUET_HAVE_BVH
Messages load_bvh(const std::string& path) {
    (void)read_bvh(path);
    return {};  // the reader reports nothing but errors
}
#endif

} // namespace

std::string input_extension(const std::string& kind) {
    if (kind == "midi") return ".mid";
    if (kind == "xml") return ".xml";
    if (kind == "bvh") return ".bvh";
    return "";
}

bool kind_built(const std::string& kind) {
#ifdef DUET_HAVE_MIDI
    if (kind == "midi") return true;
#endif
#ifdef DUET_HAVE_DANCEPLAN
    if (kind == "xml") return true;
#endif
#ifdef DUET_HAVE_BVH
    if (kind == "bvh") return true;
#endif
    return false;
}

std::vector<std::string> load_messages(const std::string& kind, const std::string& path) {
    try {
#ifdef DUET_HAVE_MIDI
        if (kind == "midi") return load_midi(path);
#endif
#ifdef DUET_HAVE_DANCEPLAN
        if (kind == "xml") return load_xml(path);
#endif
#ifdef DUET_HAVE_BVH
        if (kind == "bvh") return load_bvh(path);
#endif
    } catch (const Error& e) {
        return {std::string("error: ") + e.what()};
    }
    throw std::logic_error("no loader for bad inputs of kind '" + kind + "'");
}

} // namespace duet::reliability
