"""A mission script: load a mission file, run it in the background, watch it, cancel it if it
takes too long, and print its episode record.

    python docs/examples/run_mission.py                        # the rain demo, docs/missions/rain.yaml
    python docs/examples/run_mission.py MISSION.yaml --wall-limit 120 --out runs/mine

The same API builds missions in code: ``Mission.from_dict({...})`` takes what a mission file holds
(docs/mission-format.md).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Sequence
from pathlib import Path

from executive.api import Mission

RAIN = Path(__file__).resolve().parents[1] / "missions" / "rain.yaml"


def main(argv: Sequence[str] | None = None) -> int:
    """Run one mission; 0 when its record says success."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "mission", nargs="?", type=Path, default=RAIN, help="mission file (default: the rain demo)"
    )
    parser.add_argument("--out", type=Path, default=None, help="run folder (default runs/<timestamp>/)")
    parser.add_argument("--wall-limit", type=float, default=300.0, help="cancel after this many wall seconds")
    args = parser.parse_args(argv)

    mission = Mission.load(args.mission)  # MissionFileError names the file, the field and the reason
    handle = mission.start(out=args.out, viz="none")  # this script prints its own progress
    started = time.monotonic()
    last = None
    while not handle.done():
        status = handle.status()
        subtask = status.subtask or "-"
        line = f"[{status.state}] t={status.t:5.1f} s  {subtask}  reported: {list(status.reported)}"
        if line != last:
            print(line)
            last = line
        if time.monotonic() - started > args.wall_limit:
            print(f"still running after {args.wall_limit:.0f} s of wall time: cancelling")
            handle.cancel()
            break
        time.sleep(0.5)
    record = handle.wait()
    print(json.dumps({k: v for k, v in record.to_json().items() if k != "extra"}, indent=2))
    print(f"run folder: {handle.run_dir}")
    return 0 if record.success else 1


if __name__ == "__main__":
    sys.exit(main())
