"""``python -m benchmarks NAME [--json FILE] [--quick]``: run one benchmark (or ``all``).

Each benchmark is a module ``benchmarks/<NAME>.py`` with ``run(quick: bool) -> list[BenchRecord]``.
"""

from __future__ import annotations

import argparse
import importlib
import json
import os
import sys
from pathlib import Path

BENCHMARKS = ("mapping", "frontiers", "scoring", "planner", "executive", "hotpaths")


def _available() -> list[str]:
    here = Path(__file__).parent
    return [name for name in BENCHMARKS if (here / f"{name}.py").exists()]


def main(argv: list[str] | None = None) -> int:
    """Parse arguments, run the benchmarks, print a table and optionally write JSON."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    parser = argparse.ArgumentParser(prog="python -m benchmarks")
    parser.add_argument("name", choices=[*_available(), "all"])
    parser.add_argument("--json", type=Path, help="write the records to this file")
    parser.add_argument("--quick", action="store_true", help="small workloads (for tests)")
    args = parser.parse_args(argv)
    names = _available() if args.name == "all" else [args.name]
    records = []
    for name in names:
        module = importlib.import_module(f"benchmarks.{name}")
        for record in module.run(quick=args.quick):
            records.append(record.to_json())
            print(
                f"{record.name:<12} {record.workload:<44} ours {record.ours_ms:9.3f} ms  "
                f"{record.peer:<22} {record.peer_ms:9.3f} ms  ratio {record.ratio:7.2f}",
                flush=True,
            )
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(records, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
