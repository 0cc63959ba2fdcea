"""Each bench script writes what it prints into its own section of docs/benchmarks.md, stamped
with the date, the commit and the command line, between markers that keep the other sections
(and the notes written round them) as they are.

    from report import written
    sys.exit(written("noise", "Digitised boundaries", main))

The section is ``<!-- bench/noise.py -->`` ... ``<!-- /bench/noise.py -->``: replaced in place
on the next run, added at the end the first time. Output that holds a Markdown table is written
as it is; any other output in a code block. ``BOUSTRO_BENCH_DOC=0`` (or a failed run) writes
nothing.
"""

from __future__ import annotations

import contextlib
import datetime
import io
import os
import re
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "benchmarks.md"
#: Lines a library prints while it waits, no part of a result (pymavlink's reconnecting).
CHATTER = re.compile(r"^\[Errno \d+\] .* sleeping$")


def stamp() -> str:
    """Today's date (UTC) and the commit, ``-dirty`` when the tree has changes."""
    def git(*args: str) -> str:
        r = subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True,
                           check=False)
        return r.stdout.strip()

    commit = git("rev-parse", "--short", "HEAD") or "unknown"
    dirty = "-dirty" if git("status", "--porcelain", "--untracked-files=no") else ""
    return f"{datetime.datetime.now(datetime.UTC):%Y-%m-%d} at {commit}{dirty}"


def section(script: str, title: str, output: str, argv: list[str] | None = None,
            when: str | None = None) -> str:
    """The section's text: its heading, who wrote it ``when`` (default now, :func:`stamp`),
    and ``output`` (without library chatter)."""
    argv = sys.argv[1:] if argv is None else argv
    command = " ".join(["python", f"bench/{script}.py", *argv])
    body = "\n".join(line for line in output.strip("\n").splitlines()
                     if not CHATTER.match(line))
    if not re.search(r"^\|.*\|\s*$", body, re.MULTILINE):
        body = f"```\n{body}\n```"
    return (f"<!-- bench/{script}.py -->\n## {title}\n\n"
            f"Written by `{command}` on {when or stamp()}.\n\n{body}\n"
            f"<!-- /bench/{script}.py -->\n")


def put(script: str, text: str, doc: Path = DOC) -> None:
    """Replace the script's section in ``doc`` by ``text`` (or add it at the end)."""
    old = doc.read_text(encoding="utf-8") if doc.exists() else "# Benchmarks\n"
    start, end = f"<!-- bench/{script}.py -->", f"<!-- /bench/{script}.py -->"
    if start in old and end in old:
        i, j = old.index(start), old.index(end) + len(end)
        new = old[:i] + text.rstrip("\n") + old[j:]
    else:
        new = old.rstrip("\n") + "\n\n" + text
    doc.write_text(new, encoding="utf-8")


class _Tee(io.TextIOBase):
    def __init__(self, out) -> None:
        self.out, self.buf = out, io.StringIO()

    def write(self, s: str) -> int:
        self.out.write(s)
        self.buf.write(s)
        return len(s)

    def flush(self) -> None:
        self.out.flush()


def written(script: str, title: str, main: Callable[[], int | None]) -> int:
    """Run ``main``, printing as it prints; when it succeeds, its output becomes the
    script's section of docs/benchmarks.md. Returns its exit code."""
    when = stamp()  # the code that runs, not the tree when it ends
    tee = _Tee(sys.stdout)
    with contextlib.redirect_stdout(tee):
        code = main() or 0
    if code == 0 and os.environ.get("BOUSTRO_BENCH_DOC", "1") != "0":
        put(script, section(script, title, tee.buf.getvalue(), when=when))
    return code
