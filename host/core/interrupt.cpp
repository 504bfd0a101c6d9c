// The interrupt flag of duet/interrupt.h.
#include "duet/interrupt.h"

#include <atomic>

#include "duet/error.h"

namespace duet {
namespace {

std::atomic<bool> interrupt_requested{false};
// A signal handler may only touch lock-free atomics.
static_assert(std::atomic<bool>::is_always_lock_free);

} // namespace

void request_interrupt() noexcept { interrupt_requested.store(true); }

void clear_interrupt() noexcept { interrupt_requested.store(false); }

bool take_interrupt() noexcept { return interrupt_requested.exchange(false); }

void throw_if_interrupted() {
    if (take_interrupt()) throw Error("interrupted!");
}

} // namespace duet
