#!/usr/bin/env bash
# interrupt.sh TESSERA OUTDIR: starts large renders and interrupts them (SIGINT, SIGTERM) at
# several moments, from mid-render to mid-write. Passes when no run leaves a temporary or
# partial file: every file in OUTDIR is complete (readable by `tessera compare`).
set -u
tessera=$1 out=$2
fail=0 interrupted=0
for sig in INT TERM; do
  for delay in 0.5 1.5 2.5 3.5; do
    rm -rf "$out"
    # A script's background jobs start with SIGINT ignored; perl (in every Debian) restores
    # the default disposition before exec, as an interactive shell's Ctrl-C would find it.
    perl -e '$SIG{INT} = "DEFAULT"; exec @ARGV' "$tessera" render cornell --width 2048 --height 2048 --ssao-samples 1 \
      --threads 2 --out "$out" --quiet &
    pid=$!
    sleep "$delay"
    kill -s "$sig" "$pid" 2>/dev/null
    wait "$pid"
    status=$?
    [[ $status -ne 0 ]] && interrupted=$((interrupted + 1))
    if [[ -d "$out" ]]; then
      if ls -A "$out" | grep -q '\.tmp$'; then echo "FAIL: SIG$sig after ${delay}s left: $(ls -A "$out" | grep tmp)"; fail=1; fi
      # Each check is a process start (~0.5 s, the dynamic loader): two at a time.
      unreadable=$(find "$out" -maxdepth 1 \( -name '*.png' -o -name '*.exr' \) -print0 |
        xargs -0 -r -P 2 -I{} sh -c '"$1" compare "$2" "$2" >/dev/null 2>&1 || echo "$2"' sh "$tessera" {})
      [[ -z "$unreadable" ]] || { echo "FAIL: SIG$sig after ${delay}s: unreadable: $unreadable"; fail=1; }
    fi
    echo "SIG$sig after ${delay}s: exit $status, $(ls -A "$out" 2>/dev/null | wc -l) complete files"
  done
done
[[ $interrupted -gt 0 ]] || { echo "FAIL: no render was interrupted (too fast?)"; fail=1; }
exit $fail
