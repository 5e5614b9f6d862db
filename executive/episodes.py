"""The benchmark's ``run_episode``: one (episode, method, trial) in the simulator, as a record.

Picklable (a module-level function), so ``sim.bench`` can run it in worker processes. Each
episode writes a small run folder (events, episode record, reasoner calls, best views; no
recording) under ``$VLNAV_BENCH_RUNS`` when that is set, else under a temporary folder that is
removed afterwards.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path
from typing import Any

from executive.runner import SimRunConfig, run_in_simulation
from sim.tasks import EpisodeSpec

RUNS_ENV = "VLNAV_BENCH_RUNS"

BENCH_TICK_HZ = 5.0
"""The tree's tick rate in benchmark episodes, Hz of simulated time (the same for every method).

Half the 10 Hz of ``vlnav run``: the robot's path following and collision checks run at the
simulator's 20 Hz physics rate either way, the tick only decides; at 1 m/s a decision comes
every 0.2 m. It halves the cost of a simulated second (see docs/benchmark.md).
"""


def run_episode(spec: EpisodeSpec, method: str, trial: int, seed: int) -> dict[str, Any]:
    """Run ``spec`` with ``method`` (trial ``trial``, seed ``seed``) and return its EPISODE record."""
    root = os.environ.get(RUNS_ENV)
    keep = root is not None
    base = Path(root) if root else Path(tempfile.mkdtemp(prefix="vlnav-episode-"))
    out = base / spec.suite / spec.episode_id / method / f"trial{trial}" if keep else base / "run"
    try:
        config = SimRunConfig(
            scene=spec.scene,
            instruction=spec.instruction,
            targets=tuple(spec.targets),
            method=method,
            seed=seed,
            time_limit_s=spec.time_limit_s,
            success_radius_m=spec.success_radius_m,
            start=spec.start,
            viz="none",
            out=out,
            suite=spec.suite,
            episode=spec.episode_id,
            trial=trial,
            tick_hz=BENCH_TICK_HZ,
        )
        record = run_in_simulation(config).record.to_json()
        record["scene"] = spec.scene_name
        return record
    finally:
        if not keep:
            shutil.rmtree(base, ignore_errors=True)
