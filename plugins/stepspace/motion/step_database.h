// step_database.h: the example steps StepSpace chooses from, with nearest-neighbour queries.
//
// Built from BVH clips (contacts -> steps, plus a mirrored copy of every step); saved to and
// loaded from a text cache file that records each clip's path, size and frame count, so a
// cache whose clips changed is refused. Queries compare normalized step parameters: each
// dimension divided by its spread (standard deviation) in the database, angles wrapped.
#pragma once

#include "steps.h"

#include <memory>
#include <string>
#include <vector>

namespace duet::stepspace {

struct ClipInfo {
    std::string path;        // as given when building
    long long bytes = 0;     // file size when the database was built
    int frames = 0;
    double frame_time = 0;
    int contacts = 0;
    int rejected = 0;        // swings without a support (not made into steps)
};

struct StepMatch {
    int step = -1;           // index into StepDatabase::steps()
    double distance = 0;     // weighted squared normalized distance
};

class StepDatabase {
public:
    StepDatabase() = default;

    // Loads each BVH file and adds its steps. Throws duet::Error naming the file that failed.
    static StepDatabase from_files(const std::vector<std::string>& paths);
    // Adds one clip (already loaded); `path` is what it is recorded as.
    void add_clip(std::shared_ptr<const Motion> motion, const std::string& path, long long bytes = 0);

    const std::vector<Step>& steps() const { return steps_; }
    const std::vector<ClipInfo>& clips() const { return clips_; }
    int size() const { return int(steps_.size()); }
    // The spread used to normalize each parameter.
    const std::array<double, StepParams::size>& spread() const { return spread_; }

    // The motion of a clip (read from its path on first use after load()).
    std::shared_ptr<const Motion> motion(int clip) const;

    // The k steps of foot `foot` nearest to `target`; `weights` multiplies each normalized
    // squared difference (all 1 by default); with `clips`, only steps of the clips it marks
    // (clips[c] != 0). Ties go to the lower index (deterministic). The one nearest-step search:
    // synthesis chooses its candidates with it.
    std::vector<StepMatch> query(const StepParams& target, Foot foot, int k = 1,
                                 const std::array<double, StepParams::size>& weights = unit_weights(),
                                 const std::vector<char>* clips = nullptr) const;
    static std::array<double, StepParams::size> unit_weights();

    std::string serialize() const;
    static StepDatabase parse(std::string_view text, const std::string& name);
    void save(const std::string& path) const;
    // Reads a cache file; with `check_clips`, refuses it when a clip's size on disk changed.
    static StepDatabase load(const std::string& path, bool check_clips = true);

private:
    void update_spread();

    std::vector<ClipInfo> clips_;
    std::vector<Step> steps_;
    std::array<double, StepParams::size> spread_{};
    mutable std::vector<std::shared_ptr<const Motion>> motions_;
};

} // namespace duet::stepspace

namespace duet::stepspace {

// The folder holding the built-in example steps (media/steps): the working folder's
// media/steps, $DUET_SOURCE_DIR/media/steps, or <exe>/../share/duet/media/steps; "" if none.
std::string find_builtin_steps_dir();
// The built-in set: every media/steps/*.bvh in name order; when the folder is absent, the same
// clips made in memory by the procedural step model (procedural_steps.h).
StepDatabase builtin_database();

} // namespace duet::stepspace
