#pragma once
// Stopping a debugger at one shader invocation. `tessera render ... --break-pixel X,Y[:STAGE]`
// makes each pass call tessera_debug_break() right before it runs its shader for pixel (X, Y)
// (every fragment there, for the G-buffer). In gdb: `break tessera_debug_break`, `run`, then
// `finish` and `step` land in the shader. See docs/debugging.md.

extern "C" void tessera_debug_break();

namespace tessera {

// The pixel one pass should stop at; x = -1 when it should not stop.
struct BreakAt {
    int x = -1, y = -1;
    bool at(int px, int py) const { return px == x && py == y; }
};

}  // namespace tessera

// Used as `out = (TESSERA_BREAK(stop, x, y), shader(...));` — one line, one expression: at the
// chosen pixel tessera_debug_break() is called straight from the pass's own line (a macro, not
// a function, so no frame sits in between), then the shader. In gdb, `finish` returns to that
// line and one `step` enters the shader.
#define TESSERA_BREAK(stop, x, y) ((stop).at((x), (y)) ? tessera_debug_break() : void())

namespace tessera {

}  // namespace tessera
