"""Batch benchmark: fields planned per minute against workers (1 and 2 processes, and a
dask.distributed LocalCluster of 2 worker processes), on generated fields of real-world size
(tests/fieldgen.py: 150-300 m rectangles, every third with a shed), spacing 20 m, altitude
50 m, GeoJSON and .plan per field. Also checks that the Dask summary is the pool's.

Run: ``make bench-batch`` (``--fields N`` to change the 1,000).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from boustro.main import main
from fieldgen import write


def timed(argv: list[str]) -> float:
    t = time.perf_counter()
    assert main(argv) == 0
    return time.perf_counter() - t


def main_(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fields", type=int, default=1000)
    a = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        src = write(Path(tmp) / "fields.geojson", a.fields)
        common = ["--id-field", "name", "--formats", "geojson,plan", "--spacing", "20",
                  "--altitude", "50", "-q"]
        rows = []
        for workers in (1, 2):
            out = Path(tmp) / f"w{workers}"
            t = timed(["batch", str(src), "-o", str(out), "--workers", str(workers), *common])
            rows.append((f"{workers} process{'es' if workers > 1 else ''}", t))
        from dask.distributed import LocalCluster

        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                          dashboard_address=None) as cluster:
            out = Path(tmp) / "dask"
            t = timed(["batch", str(src), "-o", str(out), "--scheduler",
                       cluster.scheduler_address, *common])
            rows.append(("dask LocalCluster, 2 workers", t))
        same = (Path(tmp) / "dask" / "summary.csv").read_text() == (
            Path(tmp) / "w2" / "summary.csv").read_text()
    base = rows[0][1]
    print(f"{a.fields} fields")
    print("| run | time s | fields per minute | speed-up over 1 process |")
    print("|---|---|---|---|")
    for label, t in rows:
        print(f"| {label} | {t:.1f} | {60 * a.fields / t:.0f} | {base / t:.2f}x |")
    print(f"dask summary identical to the pool's: {same}")
    return 0


if __name__ == "__main__":
    from report import written

    sys.exit(written("batch", "Batch: fields per minute", main_))
