"""The methods compared in the benchmark (DESIGN.md names), as settings over the same behaviours.

| method               | targets       | frontier policy                  | instances | verification |
|----------------------|---------------|----------------------------------|-----------|--------------|
| method               | targets       | frontier policy                  | instances | verification | views |
|----------------------|---------------|----------------------------------|-----------|--------------|-------|
| `vlnav`              | reasoner      | NeSy (S_VL x S_unknown + S_dist) | yes       | reasoner     | yes   |
| `vlnav-no-ibtp`      | reasoner      | NeSy                             | no        | reasoner     | yes   |
| `vlnav-no-curiosity` | reasoner      | S_VL only                        | yes       | reasoner     | yes   |
| `vlfm`               | literal nouns | value map                        | no        | none (*)     | no    |
| `frontier`           | literal nouns | closest frontier                 | no        | none (*)     | no    |
| `oracle`             | ground truth  | none: drives the shortest tour   | —         | known node   | no    |

(*) report on detection: the most confident candidate is taken without a check.

Views: view target points (beyond the paper, ``skills.view_coverage``): the unviewed part of closed rooms the
LiDAR mapped from outside joins the frontier points of the vlnav family. The baselines keep the
frontiers of their definitions.

The ``oracle`` knows the targets and their positions (``executive.oracle``): the upper bound,
limited only by planning through a map it has not seen yet, driving and the time limit.

Every method uses the same simulator, detector, seeds and limits.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from skills.scoring import ScoringParams
from skills.selection import SelectionParams
from trees.conditions.is_candidate_found import CandidateParams


@dataclass(frozen=True)
class MethodSpec:
    """How one method behaves.

    Attributes:
        name: the DESIGN.md method name.
        literal_targets: targets are the instruction's literal nouns (no reasoning).
        policy: ``nesy``, ``value_map`` or ``closest``.
        scoring: eq. 3–8 parameters (the ``nesy`` policy).
        selection: section 3.3 parameters (the ``nesy`` policy).
        verify_with_reasoner: the go-to step asks the reasoner to pick among the top-k; without it
            the highest-confidence candidate is taken (report on detection).
        candidate: when a detection stops exploration.
        value_map: the method keeps a VLFM value map.
        oracle: targets and their positions come from the ground truth (simulation only).
        close_look: before a report, wait by a node verified without a caption for a close-up
            and reject it when the close look contradicts the detection
            (``trees.actions.verify_target.ConfirmParams``); off for the methods that report on
            detection, and for the oracle, whose nodes are known, not detected.
        max_go_to_attempts: failed ``go_to`` subtasks of any kind after which a candidate is
            given up (``ControllerParams.max_go_to_attempts``). The oracle plans through space
            it has not mapped, so its paths are found blocked on the way far more often.
        view_targets: the unviewed part of closed rooms is offered as target points next to the
            frontier points (``skills.view_coverage``).
    """

    name: str
    literal_targets: bool
    policy: str
    scoring: ScoringParams = field(default_factory=ScoringParams)
    selection: SelectionParams = field(default_factory=SelectionParams)
    verify_with_reasoner: bool = True
    candidate: CandidateParams = field(default_factory=CandidateParams)
    value_map: bool = False
    oracle: bool = False
    close_look: bool = True
    max_go_to_attempts: int = 10
    view_targets: bool = False


_REPORT_ON_DETECTION = CandidateParams(min_confidence=0.5, strong_confidence=0.5, need_caption=False)

METHODS: dict[str, MethodSpec] = {
    "vlnav": MethodSpec("vlnav", literal_targets=False, policy="nesy", view_targets=True),
    "vlnav-no-ibtp": MethodSpec(
        "vlnav-no-ibtp",
        literal_targets=False,
        policy="nesy",
        selection=SelectionParams(use_instances=False),
        view_targets=True,
    ),
    "vlnav-no-curiosity": MethodSpec(
        "vlnav-no-curiosity",
        literal_targets=False,
        policy="nesy",
        scoring=ScoringParams(use_distance=False, use_unknown=False),
        view_targets=True,
    ),
    "vlfm": MethodSpec(
        "vlfm",
        literal_targets=True,
        policy="value_map",
        verify_with_reasoner=False,
        candidate=_REPORT_ON_DETECTION,
        value_map=True,
        close_look=False,
    ),
    "frontier": MethodSpec(
        "frontier",
        literal_targets=True,
        policy="closest",
        verify_with_reasoner=False,
        candidate=_REPORT_ON_DETECTION,
        close_look=False,
    ),
    "oracle": MethodSpec(
        "oracle",
        literal_targets=False,
        policy="closest",
        candidate=_REPORT_ON_DETECTION,
        oracle=True,
        close_look=False,
        max_go_to_attempts=40,
    ),
}


def get_method(name: str) -> MethodSpec:
    """The method called ``name``; a clear error listing the known ones otherwise."""
    try:
        return METHODS[name]
    except KeyError:
        raise ValueError(f"unknown method {name!r}; known: {', '.join(METHODS)}") from None
