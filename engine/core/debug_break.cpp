#include "core/debug_break.hpp"

// Never inlined and never optimised away: a debugger needs a real function to stop at, and
// the empty asm statement is a side effect the compiler must keep.
extern "C" __attribute__((noinline, used)) void tessera_debug_break() { asm volatile(""); }
