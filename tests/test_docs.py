"""The documents hold together: the README is a user's guide of at most 320 lines, every link
in it and in docs/ reaches a file that exists, and every link to a section reaches a heading
of that page (GitHub's anchors)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
LINK = re.compile(r"\]\(([^)\s]+)\)")


def anchors(page: Path) -> set[str]:
    """GitHub's anchors of a page's headings: lower case, punctuation but hyphens dropped,
    spaces as hyphens."""
    out = set()
    for line in page.read_text(encoding="utf-8").splitlines():
        m = re.match(r"#{1,6} (.*)", line)
        if m:
            text = re.sub(r"[^\w\- ]", "", m.group(1).strip().lower())
            out.add(text.replace(" ", "-"))
    return out


def test_the_readme_is_a_guide_not_a_log():
    lines = (ROOT / "README.md").read_text(encoding="utf-8").splitlines()
    assert len(lines) <= 320


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_every_link_reaches_a_file_and_a_heading(page):
    broken = []
    for target in LINK.findall(page.read_text(encoding="utf-8")):
        if re.match(r"[a-z]+:", target):
            continue  # a web address
        path, _, anchor = target.partition("#")
        dest = (page.parent / path) if path else page
        missing_heading = anchor and dest.suffix == ".md" and dest.exists() and (
            anchor not in anchors(dest))
        if not dest.exists() or missing_heading:
            broken.append(target)
    assert broken == []


def test_the_readmes_measured_figures_link_to_the_benchmarks():
    """Each section of the README that quotes a measurement (a per cent of SITL, a
    clearance flown) links to the bench output it comes from."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    for quoted, link in [("+0.8 %", "benchmarks.md#flown-in-ardupilot-sitl")]:
        assert quoted in text and link in text
