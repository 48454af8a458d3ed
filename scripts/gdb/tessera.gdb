# The Tessera debugging recipe's gdb setup (docs/debugging.md), run from the repository root:
# pretty-printers for GLM and the engine's types, and a breakpoint where --break-pixel stops.
source scripts/gdb/tessera_printers.py
break tessera_debug_break
