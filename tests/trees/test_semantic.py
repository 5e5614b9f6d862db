"""The mission's semantic memory: reports and their targets."""

import dataclasses

import pytest

from memory.images import ImageMemory
from memory.scene_graph import SceneGraph
from skills.instances import InstancePool
from skills.scoring import VLScoreBook
from trees.semantic import SemanticMemory, TargetReport


class _NoDetector:
    def detect(self, frame, prompts):
        return []


def _memory() -> SemanticMemory:
    return SemanticMemory(
        detector=_NoDetector(),
        graph=SceneGraph(),
        instances=InstancePool(),
        vl_book=VLScoreBook((10, 10), 0.1, (0.0, 0.0)),
        images=ImageMemory(None),
    )


def _report(target: str, node_id: str, t: float) -> TargetReport:
    return TargetReport(target, node_id, "umbrella", (2.0, 1.0), (1.0, 1.0, 0.0), t)


def test_reported_targets_are_the_distinct_target_names_of_the_reports() -> None:
    memory = _memory()
    assert memory.reported_targets() == set()
    memory.reports.append(_report("umbrella", "obj_1", 3.0))
    memory.reports.append(_report("rain boots", "obj_4", 9.5))
    memory.reports.append(_report("umbrella", "obj_2", 12.0))  # a second instance of one target
    assert memory.reported_targets() == {"umbrella", "rain boots"}
    assert [r.node_id for r in memory.reports] == ["obj_1", "obj_4", "obj_2"]


def test_defaults_are_per_mission_not_shared() -> None:
    a, b = _memory(), _memory()
    a.reports.append(_report("umbrella", "obj_1", 1.0))
    a.seen_objects.add(3)
    assert b.reports == [] and b.seen_objects == set()
    assert a.value_map is None


def test_a_report_is_immutable() -> None:
    report = _report("umbrella", "obj_1", 1.0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        report.t = 2.0  # type: ignore[misc]
