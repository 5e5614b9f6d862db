"""Instance-based target points (IBTP, paper 3.2.2): detections worth a closer look, kept across ticks.

The vision-language detector reports candidate instance centres ``(q_x, q_y, confidence)`` in the
map frame (metres), each answering one prompt (its ``label``). A candidate is retained when its
confidence exceeds ``tau_det``; retained candidates that land close together (same voxel of side
``voxel_m``, or within ``voxel_m`` of an existing point) are merged, as the paper's voxel-grid
filter does, keeping the maximum confidence and a confidence-weighted position.

A point leaves the active set when the mission is done with it (:class:`RetireReason`). A retired
point keeps blocking its location for its label: later detections of the same label in its voxel,
within ``voxel_m`` of it, or on the same scene-graph node are ignored, so the robot does not drive
back to a look-alike it has already rejected. Other labels are unaffected: an umbrella detection is
not suppressed because a rain-boots candidate at the same place was rejected.

In the paper an instance point carries only the VL score S_VL; here its ``confidence`` plays that
role (the scoring module turns it into S_VL), and :meth:`InstancePool.arrays` exposes the active
points as arrays for vectorised scoring.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Iterable
from dataclasses import dataclass, replace
from enum import Enum

import numpy as np
import numpy.typing as npt

logger = logging.getLogger(__name__)

NodeId = int | str


class RetireReason(Enum):
    """Why an instance point left the active set."""

    VERIFIED = "verified"  # confirmed as the target (and reported)
    REJECTED = "rejected"  # seen up close or judged by the verifier: not the target
    REACHED = "reached"  # the robot arrived; the goal is used up whatever the verdict


class InstanceError(KeyError):
    """An instance point id that is not active (unknown, or already retired)."""


@dataclass(frozen=True)
class InstanceParams:
    """Parameters of the instance pool.

    Attributes:
        tau_det: detection threshold; a candidate is kept only when its confidence is larger,
            unitless in ``[0, 1]``. It must sit below what a glimpse of the true target scores
            from afar, or IBTP never fires where it matters (paper 3.2.2: a glimpse of what
            *might* be the target draws the robot closer): beyond 5 m the simulated detector
            sees only an object's shape category, and the exact target then scores at most
            ``sigmoid(10 (0.76 - 0.78)) * exp(-d / 30 m)`` = 0.38 at 5 m, 0.32 at 10 m and 0.30 at
            12 m (noise free, on axis, a large mask; docs/perception.md). 0.3 admits those
            glimpses to about 12 m; 0.4 admitted none beyond 5 m.
        voxel_m: side of the voxel-grid filter cells and radius of the merge/suppression
            neighbourhood, metres.
    """

    tau_det: float = 0.3
    voxel_m: float = 0.5

    def __post_init__(self) -> None:
        if not 0.0 <= self.tau_det <= 1.0:
            raise ValueError(f"tau_det must be in [0, 1], got {self.tau_det}")
        if self.voxel_m <= 0.0:
            raise ValueError(f"voxel_m must be > 0 m, got {self.voxel_m}")


@dataclass(frozen=True)
class Detection:
    """One candidate instance centre from the detector.

    Attributes:
        x: q_x, map-frame x, metres.
        y: q_y, map-frame y, metres.
        confidence: how likely it matches the prompt, unitless in ``[0, 1]``.
        label: the prompt (target label) this detection answers.
        node_id: the scene-graph object node it belongs to, when known.
    """

    x: float
    y: float
    confidence: float
    label: str
    node_id: NodeId | None = None


@dataclass(frozen=True)
class InstancePoint:
    """One instance-based target point.

    Attributes:
        id: unique within the pool, never reused.
        xy: confidence-weighted mean position of the merged detections, metres, map frame.
        confidence: maximum confidence of the merged detections, unitless (the S_VL input).
        label: the prompt the detections answer.
        node_id: the scene-graph node, when a detection named one.
        first_seen_t: time of the first merged detection, seconds (mission clock).
        last_seen_t: time of the latest merged detection, seconds.
        hits: number of merged detections.
    """

    id: int
    xy: tuple[float, float]
    confidence: float
    label: str
    node_id: NodeId | None
    first_seen_t: float
    last_seen_t: float
    hits: int = 1


@dataclass(frozen=True)
class RetiredPoint:
    """A point that left the active set, with why and when."""

    point: InstancePoint
    reason: RetireReason
    voxel: tuple[int, int]


@dataclass(frozen=True)
class InstanceArrays:
    """Active points as arrays, row ``i`` for the same point in each.

    Attributes:
        ids: ``(N,)`` int64 point ids.
        xy: ``(N, 2)`` positions, metres, map frame.
        confidence: ``(N,)`` confidences, unitless.
    """

    ids: npt.NDArray[np.int64]
    xy: npt.NDArray[np.float64]
    confidence: npt.NDArray[np.float64]


@dataclass(frozen=True)
class AddReport:
    """What one :meth:`InstancePool.add` did.

    Attributes:
        created: ids of the points created.
        merged: ids of existing points that absorbed a detection (each id once).
        below_threshold: detections dropped for confidence ``<= tau_det``.
        suppressed: detections dropped because a retired point blocks their location.
    """

    created: tuple[int, ...]
    merged: tuple[int, ...]
    below_threshold: int
    suppressed: int


class InstancePool:
    """Instance-based target points of one mission, merged and persisted across ticks.

    Args:
        params: threshold and voxel size.
    """

    def __init__(self, params: InstanceParams | None = None) -> None:
        self.params = params if params is not None else InstanceParams()
        self._active: dict[int, InstancePoint] = {}
        self._voxel: dict[int, tuple[int, int]] = {}  # anchor voxel of each active point
        self._weight: dict[int, float] = {}  # sum of merged confidences, for the weighted mean
        self._retired: list[RetiredPoint] = []
        self._next_id = 0

    def __len__(self) -> int:
        return len(self._active)

    def voxel_of(self, x: float, y: float) -> tuple[int, int]:
        """Voxel index ``(floor(x / voxel_m), floor(y / voxel_m))`` of a map-frame point in metres."""
        size = self.params.voxel_m
        return (math.floor(x / size), math.floor(y / size))

    def add(self, detections: Iterable[Detection], t: float) -> AddReport:
        """Threshold, suppress, merge or create, in the order given.

        Args:
            detections: this tick's candidates.
            t: their time, seconds on the mission clock.

        Returns:
            What happened to them.
        """
        created: list[int] = []
        merged: list[int] = []
        below = suppressed = 0
        for det in detections:
            if not det.confidence > self.params.tau_det:
                below += 1
                continue
            voxel = self.voxel_of(det.x, det.y)
            if self._blocked(det, voxel):
                suppressed += 1
                continue
            target = self._merge_target(det, voxel)
            if target is None:
                created.append(self._create(det, voxel, t))
            else:
                self._merge(target, det, t)
                if target not in merged and target not in created:
                    merged.append(target)
        if below or suppressed:
            logger.debug("instances: %d below tau_det, %d suppressed by retired points", below, suppressed)
        return AddReport(tuple(created), tuple(merged), below, suppressed)

    def retire(self, point_id: int, reason: RetireReason) -> InstancePoint:
        """Remove an active point for good; its location stays blocked for its label.

        Raises:
            InstanceError: ``point_id`` is not an active point.
        """
        if point_id not in self._active:
            raise InstanceError(f"no active instance point {point_id}")
        point = self._active.pop(point_id)
        self._weight.pop(point_id)
        self._retired.append(RetiredPoint(point, reason, self._voxel.pop(point_id)))
        logger.debug("instance %d (%s) retired: %s", point_id, point.label, reason.value)
        return point

    def get(self, point_id: int) -> InstancePoint:
        """The active point ``point_id``.

        Raises:
            InstanceError: ``point_id`` is not an active point.
        """
        if point_id not in self._active:
            raise InstanceError(f"no active instance point {point_id}")
        return self._active[point_id]

    def active(self, label: str | None = None) -> list[InstancePoint]:
        """Active points (of ``label`` only, when given), by increasing id."""
        return [p for p in self._active.values() if label is None or p.label == label]

    def retired(self) -> list[RetiredPoint]:
        """Retired points in retirement order."""
        return list(self._retired)

    def arrays(self, label: str | None = None) -> InstanceArrays:
        """The active points (of ``label`` only, when given) as arrays for vectorised scoring."""
        points = self.active(label)
        return InstanceArrays(
            ids=np.array([p.id for p in points], dtype=np.int64),
            xy=np.array([p.xy for p in points], dtype=np.float64).reshape(-1, 2),
            confidence=np.array([p.confidence for p in points], dtype=np.float64),
        )

    def _near(
        self, det: Detection, xy: tuple[float, float], voxel: tuple[int, int], anchor: tuple[int, int]
    ) -> bool:
        return voxel == anchor or math.hypot(det.x - xy[0], det.y - xy[1]) <= self.params.voxel_m

    def _blocked(self, det: Detection, voxel: tuple[int, int]) -> bool:
        for gone in self._retired:
            if gone.point.label != det.label:
                continue
            same_node = det.node_id is not None and det.node_id == gone.point.node_id
            if same_node or self._near(det, gone.point.xy, voxel, gone.voxel):
                return True
        return False

    def _merge_target(self, det: Detection, voxel: tuple[int, int]) -> int | None:
        """Same node first (the scene graph already says it is one object), else the nearest near point."""
        best, best_dist = None, math.inf
        for pid, point in self._active.items():
            if point.label != det.label:
                continue
            if det.node_id is not None and det.node_id == point.node_id:
                return pid
            dist = math.hypot(det.x - point.xy[0], det.y - point.xy[1])
            if self._near(det, point.xy, voxel, self._voxel[pid]) and dist < best_dist:
                best, best_dist = pid, dist
        return best

    def _create(self, det: Detection, voxel: tuple[int, int], t: float) -> int:
        pid = self._next_id
        self._next_id += 1
        self._active[pid] = InstancePoint(
            id=pid,
            xy=(float(det.x), float(det.y)),
            confidence=float(det.confidence),
            label=det.label,
            node_id=det.node_id,
            first_seen_t=t,
            last_seen_t=t,
        )
        self._voxel[pid] = voxel
        self._weight[pid] = float(det.confidence)
        return pid

    def _merge(self, pid: int, det: Detection, t: float) -> None:
        point, weight = self._active[pid], self._weight[pid]
        total = weight + det.confidence
        xy = (
            (point.xy[0] * weight + det.x * det.confidence) / total,
            (point.xy[1] * weight + det.y * det.confidence) / total,
        )
        self._active[pid] = replace(
            point,
            xy=(float(xy[0]), float(xy[1])),
            confidence=max(point.confidence, float(det.confidence)),
            node_id=point.node_id if point.node_id is not None else det.node_id,
            last_seen_t=t,
            hits=point.hits + 1,
        )
        self._weight[pid] = float(total)
