"""The Python API for mission scripts, and the ``vlnav mission`` command.

```python
from executive.api import Mission

mission = Mission.load("docs/missions/rain.yaml")
handle = mission.start()              # runs in a background thread
print(handle.status())                # state, mission time, subtask, reported targets
record = handle.wait(timeout=600.0)   # the EpisodeRecord (DESIGN.md), once it has ended
```

``handle.cancel()`` stops the mission at its next tick (every running leaf is terminated and the
robot stopped); ``wait`` then returns the record of the cancelled mission. A simulated mission
runs in-process and owns the process-wide py_trees blackboard while it runs, so one process runs
one mission at a time (:class:`MissionBusyError` otherwise). ROS missions are not run through this
API: ``vlnav mission FILE`` hands them to the ROS 2 node.

Reports (``report`` in the mission file) are handled here, as an event listener of the run:
``log`` writes a line on the ``vlnav.reports`` logger, ``file`` appends one JSON line per report
to a file. Given-up targets (per-target budgets) are reported the same way.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import logging
import sys
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from executive.episode import EpisodeRecord
from executive.mission import MissionExecutive
from executive.mission_file import (
    DEFAULT_REPORT_FILE,
    MissionFileError,
    MissionSpec,
    ReportSpec,
    RosWorld,
    load_mission_file,
    mission_from_dict,
)
from executive.run_folder import default_run_dir
from executive.runner import VIZ_MODES, RunHooks, SimRunConfig, SimRunOutput, run_in_simulation

log = logging.getLogger(__name__)
report_log = logging.getLogger("vlnav.reports")

_REPORTED_EVENTS = ("target_reported", "target_given_up")
_one_mission = threading.Lock()


class MissionBusyError(RuntimeError):
    """A simulated mission is already running in this process."""


class RunFolderExistsError(ValueError):
    """The run folder already holds a run (its logs would be appended to, and a replay confused)."""


class MissionRunError(RuntimeError):
    """The mission's run raised (the original exception is the ``__cause__``)."""


@dataclass(frozen=True)
class MissionStatus:
    """A snapshot of a running (or finished) mission.

    Attributes:
        state: ``starting`` (building the world), ``running``, ``finished`` or ``error`` (the run
            raised; ``wait`` re-raises it).
        t: mission time of the latest event, seconds.
        subtask: name of the subtree in the mission slot (``ExploreWhilePlanning``, ``GoTo:...``).
        targets: the planner's targets (after the first plan).
        reported: targets reported so far, in order.
        given_up: targets given up (their time budget ran out).
        outcome: ``succeeded`` / ``failed`` / ``timed_out`` / ``cancelled`` once ended.
        failure_cause: the executive's failure cause once ended (the record's may be the judge's).
        error: the exception text in state ``error``.
    """

    state: str
    t: float = 0.0
    subtask: str | None = None
    targets: tuple[str, ...] = ()
    reported: tuple[str, ...] = ()
    given_up: tuple[str, ...] = ()
    outcome: str | None = None
    failure_cause: str | None = None
    error: str | None = None


class ReportSink:
    """Does what the mission file's ``report`` says with every report (an event listener).

    Args:
        spec: ``log`` or ``file``.
        run_dir: the run folder (a file report without a path goes to ``reports.jsonl`` there).
        mission: the mission's name, copied into every report.
    """

    def __init__(self, spec: ReportSpec, run_dir: Path, mission: str) -> None:
        if spec.kind not in ("log", "file"):
            raise ValueError(f"a simulated mission reports to log or file, not {spec.kind!r}")
        self.spec = spec
        self.mission = mission
        self.path = (spec.path or run_dir / DEFAULT_REPORT_FILE) if spec.kind == "file" else None
        self._lock = threading.Lock()

    def __call__(self, t: float, event: str, data: Mapping[str, Any]) -> None:
        """Handle one run event (only reports and given-up targets are acted on)."""
        if event not in _REPORTED_EVENTS:
            return
        record = {"mission": self.mission, "t": round(float(t), 3), "event": event, **data}
        if self.path is None:
            if event == "target_reported":
                report_log.info(
                    "%s: reported %r: %s (%s) at t=%.1f s",
                    self.mission, data.get("target"), data.get("label"), data.get("node"), t,
                )  # fmt: skip
            else:
                report_log.info(
                    "%s: gave up %r after %s s (its time budget ran out)",
                    self.mission,
                    data.get("target"),
                    data.get("after_s"),
                )
            return
        with self._lock:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            with self.path.open("a", encoding="utf-8") as handle:
                handle.write(json.dumps(record, default=str) + "\n")


class MissionHandle:
    """A mission running in a background thread (see :meth:`Mission.start`).

    Attributes:
        run_dir: the run folder it writes.
        config: the simulator run it executes.
    """

    def __init__(self, config: SimRunConfig, report: ReportSpec, mission_name: str) -> None:
        assert config.out is not None
        self.config = config
        self.run_dir: Path = config.out
        self._lock = threading.Lock()
        self._status = MissionStatus(state="starting")
        self._done = threading.Event()
        self._cancel = threading.Event()
        self._executive: MissionExecutive | None = None
        self._output: SimRunOutput | None = None
        self._error: BaseException | None = None
        sink = ReportSink(report, self.run_dir, mission_name)
        self._hooks = RunHooks(listeners=(self._on_event, sink), on_executive=self._on_executive)
        self._thread = threading.Thread(target=self._run, name=f"vlnav-mission-{mission_name}", daemon=True)

    # -- the public API ---------------------------------------------------------------------------

    def wait(self, timeout: float | None = None) -> EpisodeRecord:
        """Block until the mission has ended; its episode record.

        Args:
            timeout: wall seconds to wait at most; ``None`` waits as long as it takes.

        Raises:
            TimeoutError: it is still running after ``timeout``.
            MissionRunError: the run raised (the exception is the cause).
        """
        if not self._done.wait(timeout):
            raise TimeoutError(f"the mission is still running after {timeout} s (run folder {self.run_dir})")
        if self._error is not None:
            raise MissionRunError(f"the mission's run failed: {self._error!r}") from self._error
        assert self._output is not None
        return self._output.record

    def cancel(self) -> None:
        """Stop the mission at its next tick (thread-safe; also before it has started ticking)."""
        self._cancel.set()
        with self._lock:
            executive = self._executive
        if executive is not None:
            executive.cancel()

    def status(self) -> MissionStatus:
        """The latest status snapshot."""
        with self._lock:
            return self._status

    def done(self) -> bool:
        """Whether the mission has ended (or its run raised)."""
        return self._done.is_set()

    @property
    def output(self) -> SimRunOutput:
        """Everything the run produced (after :meth:`wait` returned)."""
        if self._output is None:
            raise RuntimeError("the mission has not finished (call wait() first)")
        return self._output

    # -- the mission thread -----------------------------------------------------------------------

    def _start(self) -> None:
        self._thread.start()

    def _run(self) -> None:
        try:
            self._output = run_in_simulation(self.config, self._hooks)
            self._update(state="finished")
        except BaseException as exc:  # re-raised to the caller of wait()
            log.exception("mission run failed")
            self._error = exc
            self._update(state="error", error=repr(exc))
        finally:
            _one_mission.release()
            self._done.set()

    def _on_executive(self, executive: MissionExecutive) -> None:
        with self._lock:
            self._executive = executive
        if self._cancel.is_set():
            executive.cancel()

    def _on_event(self, t: float, event: str, data: Mapping[str, Any]) -> None:
        changes: dict[str, Any] = {"t": round(float(t), 3)}
        status = self.status()
        if event == "mission_started":
            changes["state"] = "running"
        elif event == "subtree_swapped":
            changes["subtask"] = data.get("new")
        elif event == "plan":
            changes["targets"] = tuple(data.get("targets", ()))
        elif event == "target_reported":
            changes["reported"] = (*status.reported, str(data.get("target")))
        elif event == "target_given_up":
            changes["given_up"] = (*status.given_up, str(data.get("target")))
        elif event == "mission_ended":
            changes["outcome"] = data.get("outcome")
            changes["failure_cause"] = data.get("failure_cause")
        self._update(**changes)

    def _update(self, **changes: Any) -> None:
        with self._lock:
            self._status = dataclasses.replace(self._status, **changes)


class Mission:
    """A validated mission (a mission file, or the same mapping built in a script).

    Args:
        spec: the validated mission.
    """

    def __init__(self, spec: MissionSpec) -> None:
        self.spec = spec

    @classmethod
    def load(cls, path: str | Path) -> Mission:
        """Load and validate a mission file.

        Raises:
            MissionFileError: naming the file, the field path and the reason.
        """
        return cls(load_mission_file(path))

    @classmethod
    def from_dict(
        cls, data: Mapping[str, Any], base_dir: Path | None = None, source: str = "<memory>"
    ) -> Mission:
        """Validate a mission mapping (the mission file's format) built in code.

        Args:
            data: the mission, as a mission file would hold it.
            base_dir: what relative input paths are relative to (default: the working directory).
            source: the name errors carry.

        Raises:
            MissionFileError: naming ``source``, the field path and the reason.
        """
        return cls(mission_from_dict(dict(data), source=source, base_dir=base_dir))

    def sim_config(self, out: Path | None = None, viz: str | None = None) -> SimRunConfig:
        """The simulator run of this mission; the run folder is chosen now (``runs/<timestamp>/``)."""
        config = self.spec.sim_config(out=out, viz=viz)
        return config if config.out is not None else dataclasses.replace(config, out=default_run_dir())

    @staticmethod
    def _check_fresh(run_dir: Path) -> None:
        if any((run_dir / name).exists() for name in ("events.jsonl", "episode.json", "run.json")):
            raise RunFolderExistsError(f"{run_dir} already holds a run; choose another run folder (--out)")

    def start(self, out: Path | None = None, viz: str | None = None) -> MissionHandle:
        """Start the mission in a background thread.

        Args:
            out: run folder (default: the mission file's ``out``, else ``runs/<timestamp>/``).
            viz: ``terminal`` / ``rerun`` / ``none``, overriding the file's.

        Raises:
            MissionFileError: the mission's world is ROS (run it with ``vlnav mission``).
            MissionBusyError: another mission runs in this process.
            RunFolderExistsError: the run folder already holds a run.
        """
        if isinstance(self.spec.world, RosWorld):
            raise MissionFileError(
                self.spec.source,
                "world.ros",
                "the Python API runs simulated missions; run it with `vlnav mission`",
            )
        config = self.sim_config(out, viz)
        assert config.out is not None
        self._check_fresh(config.out)
        if not _one_mission.acquire(blocking=False):
            raise MissionBusyError("a mission is already running in this process; wait for it or cancel it")
        handle = MissionHandle(config, self.spec.report, self.spec.name)
        try:
            handle._start()
        except BaseException:
            _one_mission.release()
            raise
        return handle

    def run(
        self, out: Path | None = None, viz: str | None = None, timeout: float | None = None
    ) -> EpisodeRecord:
        """Start the mission and wait for its record (see :meth:`start` and :meth:`MissionHandle.wait`)."""
        handle = self.start(out, viz)
        try:
            return handle.wait(timeout)
        except KeyboardInterrupt:
            handle.cancel()
            handle.wait()
            raise


# ------------------------------------------------------------------------------- ROS hand-off


def run_ros_mission(spec: MissionSpec) -> int:
    """Run a ROS mission file on the ``vlnav ros`` node: start the node, send the instruction, wait.

    The node runs its own mission tree for the instruction (``executive.ros.node``); the file's
    ``time_budget_s`` replaces the node's ``mission.time_limit_s``. Ctrl-C cancels the mission.

    Returns:
        0 when the mission succeeded, 1 when it did not, 2 when ROS 2 is unavailable.
    """
    world = spec.world
    if not isinstance(world, RosWorld):
        raise MissionFileError(spec.source, "world", "not a ROS mission")
    from executive.ros import RosUnavailableError, ensure_ros_environment

    params = world.params
    if spec.time_budget_s is not None:
        params = dataclasses.replace(
            params, mission=dataclasses.replace(params.mission, time_limit_s=spec.time_budget_s)
        )
    try:
        ensure_ros_environment()
    except RosUnavailableError as exc:
        print(f"vlnav mission: {exc}", file=sys.stderr)
        return 2
    import rclpy

    from executive.ros.node import VlnavNode

    rclpy.init()
    node = VlnavNode(params)
    try:
        node.start()
        node.start_mission(spec.instruction)
        try:
            while not node.wait(0.2):
                pass
        except KeyboardInterrupt:  # an operator's Ctrl-C cancels the mission cleanly
            node.cancel()
            node.wait(10.0)
        status = node.status()
        report_log.info("%s: %s", spec.name, json.dumps(status, default=str))
        print(f"{spec.name}: {status.get('outcome')} (failure cause: {status.get('failure_cause')})")
        return 0 if status.get("outcome") == "succeeded" else 1
    finally:
        node.close()
        rclpy.try_shutdown()


# ---------------------------------------------------------------------------------- the command


def add_mission_command(sub: argparse._SubParsersAction) -> Callable[[argparse.Namespace], int]:  # type: ignore[type-arg]
    """Add ``vlnav mission FILE.yaml`` to the ``vlnav`` parser; returns its handler."""
    cmd = sub.add_parser("mission", help="run an operator mission file (docs/mission-format.md)")
    cmd.add_argument("file", type=Path, help="the mission file (YAML)")
    cmd.add_argument("--out", type=Path, default=None, help="run folder (overrides the file's out)")
    cmd.add_argument("--viz", default=None, choices=list(VIZ_MODES), help="overrides the file's viz")
    cmd.add_argument("--check", action="store_true", help="validate the file and exit")
    return cmd_mission


def cmd_mission(args: argparse.Namespace) -> int:
    """``vlnav mission``: 0 success, 1 a mission that ran and failed, 2 a bad file (raised)."""
    mission = Mission.load(args.file)
    spec = mission.spec
    if args.check:
        kind = "ROS" if isinstance(spec.world, RosWorld) else "simulated"
        print(f"{args.file}: valid ({kind} mission {spec.name!r})")
        return 0
    if isinstance(spec.world, RosWorld):
        return run_ros_mission(spec)
    if spec.report.kind == "log" and report_log.getEffectiveLevel() > logging.INFO:
        report_log.setLevel(logging.INFO)  # the operator asked for reports in the log: show them
    handle = mission.start(out=args.out, viz=args.viz)
    try:
        while not handle.done():
            time.sleep(0.2)
    except KeyboardInterrupt:  # Ctrl-C cancels the mission; its record is still written
        handle.cancel()
    record = handle.wait()
    print(mission_summary(record, handle.run_dir))
    # Without ground truth the judge has nothing to score: the executive's outcome decides.
    ok = record.success if spec.targets else record.extra.get("outcome") == "succeeded"
    return 0 if ok else 1


def mission_summary(record: EpisodeRecord, run_dir: Path) -> str:
    """A few lines for the operator: outcome, reports, given-up targets, scores, the run folder."""
    extra = record.extra
    lines = [
        f"{record.episode} · {record.scene} · {record.method} · {extra.get('outcome')} in "
        f"{record.time_s:.1f} s simulated ({record.wall_s:.1f} s wall) · path {record.path_length_m:.1f} m",
        f"targets inferred: {', '.join(extra.get('targets', [])) or '-'}",
    ]
    lines += [
        f"  reported {r['target']!r}: {r['label']} ({r['node']}) at t={r['t']:.1f} s"
        for r in extra.get("reports", [])
    ]
    lines += [
        f"  gave up {name!r} at t={t:.1f} s (time budget)" for name, t in extra.get("given_up", {}).items()
    ]
    if record.targets_total:
        lines.append(
            f"judged: {record.targets_found}/{record.targets_total} found, "
            f"{record.false_reports} false reports, success={record.success}, SPL={record.spl:.3f}"
            + (f", failure cause: {record.failure_cause}" if record.failure_cause else "")
        )
    lines.append(f"run folder: {run_dir}")
    return "\n".join(lines)


__all__ = [
    "Mission",
    "MissionBusyError",
    "MissionHandle",
    "MissionRunError",
    "MissionStatus",
    "ReportSink",
    "RunFolderExistsError",
    "add_mission_command",
    "cmd_mission",
    "mission_summary",
    "run_ros_mission",
]
