#!/usr/bin/env python3
"""Re-points docs/lecture-to-code.md at the lines that now hold what it quotes.

For every row whose quoted code occurs on exactly one line of its file, the `file:line`
reference (and its link) is set to that line; rows whose quote is gone or ambiguous are
listed, for a person to rewrite. tests/docs/check_lecture_map.sh then checks the result.
"""
import re
import sys
from pathlib import Path

root = Path(__file__).resolve().parent.parent
doc = root / "docs" / "lecture-to-code.md"
ref = re.compile(r"\[`([^`]*):(\d+)`\]\(([^)#]*)#L(\d+)\)")
out, problems = [], 0
for row in doc.read_text().splitlines():
    m = ref.search(row)
    if not row.startswith("| ") or not m:
        out.append(row)
        continue
    cells = row.split(" | ")
    quote = cells[3].strip().removeprefix("`").removesuffix("` |").removesuffix("`").replace("\\|", "|")
    lines = (root / m.group(1)).read_text().splitlines()
    hits = [i + 1 for i, line in enumerate(lines) if quote in line]
    if int(m.group(2)) in hits:  # still right
        out.append(row)
        continue
    if len(hits) != 1:
        print(f"{m.group(1)}: {len(hits)} lines hold `{quote}`", file=sys.stderr)
        problems += 1
        out.append(row)
        continue
    n = hits[0]
    out.append(row[: m.start()] + f"[`{m.group(1)}:{n}`]({m.group(3)}#L{n})" + row[m.end():])
doc.write_text("\n".join(out) + "\n")
sys.exit(1 if problems else 0)
