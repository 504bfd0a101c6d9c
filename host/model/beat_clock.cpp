// The one beat clock (duet/beat_clock.h).
#include "duet/beat_clock.h"

#include <cmath>
#include <limits>

namespace duet {

BeatClock::BeatClock(const Song* song, const DancePlan* plan) : song_(song), plan_(plan) {
    if (!plan_) return;
    for (const PlanBeat& b : plan_->beats) {
        if (!b.time || b.song_beat < 0) continue;
        const size_t i = size_t(b.song_beat);
        if (i >= written_.size()) written_.resize(i + 1, std::numeric_limits<double>::quiet_NaN());
        written_[i] = *b.time;
    }
}

double BeatClock::plan_time(long beat) const {
    if (beat >= 0 && size_t(beat) < written_.size() && !std::isnan(written_[size_t(beat)])) return written_[size_t(beat)];
    if (plan_ && plan_->beats_per_second > 0) return double(beat) / plan_->beats_per_second;
    if (song_) return song_->time_at_quarter(double(beat));  // no grid: a beat is a quarter note
    return double(beat) * 0.5;
}

double BeatClock::time(double beat) const {
    if (grid()) {
        const double whole = std::floor(beat);
        if (whole == beat && whole >= 0 && whole < double(song_->beats.size())) return song_->beats[size_t(whole)].time;
        return song_->time_at_beat(beat);
    }
    const double whole = std::floor(beat);
    const double a = plan_time(long(whole));
    if (whole == beat) return a;
    return a + (beat - whole) * (plan_time(long(whole) + 1) - a);
}

double BeatClock::beat_at(double seconds) const {
    if (grid()) return song_->beat_at(seconds);
    if (!plan_ && song_) return song_->quarter_at_time(seconds);
    // Beats are increasing in time: bisect on whole beats, then interpolate.
    long lo = 0, hi = 1;
    if (seconds <= plan_time(0)) {
        const double span = plan_time(1) - plan_time(0);
        return span > 0 ? (seconds - plan_time(0)) / span : 0.0;
    }
    while (plan_time(hi) < seconds && hi < (1L << 40)) lo = hi, hi *= 2;
    while (hi - lo > 1) {
        const long mid = lo + (hi - lo) / 2;
        (plan_time(mid) <= seconds ? lo : hi) = mid;
    }
    const double a = plan_time(lo), b = plan_time(hi);
    return b > a ? double(lo) + (seconds - a) / (b - a) : double(lo);
}

double BeatClock::bpm_at(double seconds) const {
    const double b = std::floor(beat_at(seconds));
    const double len = time(b + 1) - time(b);
    return len > 0 ? 60.0 / len : 120.0;
}

} // namespace duet
