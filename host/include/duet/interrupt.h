// duet/interrupt.h: Ctrl-C inside long C++ calls.
//
// The REPL turns SIGINT into "interrupted!" through a Lua hook (host/app/interrupt.cpp), which
// only fires when Lua runs again: a minutes-long C++ loop (viewer.render's frames) would finish
// first. So the handler also raises this flag, and such loops call throw_if_interrupted() once
// per step; the binding's guard turns the duet::Error into the Lua error.
#pragma once

namespace duet {

// Async-signal-safe: sets the flag (a lock-free atomic).
void request_interrupt() noexcept;
// Lowers the flag (before and after each chunk the REPL runs).
void clear_interrupt() noexcept;
// Whether the flag was raised, lowering it: one Ctrl-C is reported once, by whichever of the
// C++ loop and the Lua hook sees it first.
bool take_interrupt() noexcept;
// Throws duet::Error("interrupted!") when take_interrupt() says so.
void throw_if_interrupted();

} // namespace duet
