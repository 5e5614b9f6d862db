"""The 3-D scene graph of the unified symbolic memory (paper 3.1.1): object nodes, room nodes, relations.

Object nodes come from open-vocabulary detections. Each keeps what the paper lists (centroid,
highest detection score, robot pose at the best view, best-view image) plus what the planner and
the verifier need: the observation count, the best caption, a status in the target lifecycle and
the best score per detector prompt. Room nodes come from :mod:`memory.rooms`.

Edges (a networkx ``DiGraph``, attribute ``relation``):

* ``contains``: room -> object, when the object's centroid lies in the room's mask;
* ``on``: object A -> object B, when A's centroid is above B's footprint (higher by at least
  ``on_min_height_m``);
* ``next_to``: both directions between objects whose centroids are within ``next_to_m``
  horizontally (and neither is on the other).

Frames and units: map frame, metres; yaw in radians. Node ids are strings: ``obj_<n>`` and
``room_<n>``.

Data association (:meth:`SceneGraph.integrate`): detections of one frame that share a mask
(camera, time, box) are one observation answering several prompts. An observation joins the
existing object node within ``merge_radius_m`` (horizontal distance) whose prompts are most
similar to its prompts (at least ``min_label_similarity``; nearest first among equals), else a new
node is made. Two observations of one frame never join the same node. The centroid is the
confidence-weighted running mean of the observations; the best view is the highest-scoring one.
"""

from __future__ import annotations

import json
import logging
import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from enum import StrEnum
from functools import lru_cache
from typing import Any

import networkx as nx
import numpy as np
import numpy.typing as npt

from memory.rooms import UNLABELLED_ROOM, RoomLabeller, RoomSegmentation, label_rooms, match_rooms
from memory.types import Pose2D
from skills.perception import Detection

KNOWN_OBJECT_WEIGHT = 1.0e6
"""Default weight of a known object's position against observations (each weighs its confidence)."""

_SIMILARITY_MEMO_SIZE = 65536
"""Label pairs whose similarity a graph remembers before it starts over (count)."""

logger = logging.getLogger(__name__)

LabelSimilarity = Callable[[str, str], float]
"""How alike two labels are, 0..1 (the executive passes a text-embedding similarity)."""
ImageIdFn = Callable[[str, Detection], "str | None"]
"""Called with ``(node_id, detection)`` when a detection becomes a node's best view; returns the
image-memory id of the stored view (or None when no image was kept)."""

FORMAT_NAME = "vlnav.scene_graph"
FORMAT_VERSION = 1


class ObjectStatus(StrEnum):
    """Lifecycle of an object node w.r.t. the targets: detected -> verified (or rejected) -> reported."""

    CANDIDATE = "candidate"
    VERIFIED = "verified"
    REJECTED = "rejected"
    REPORTED = "reported"


class Relation(StrEnum):
    """Edge kinds of the scene graph."""

    CONTAINS = "contains"
    ON = "on"
    NEXT_TO = "next_to"


class SceneGraphError(KeyError):
    """A node id that is not in the graph, or of the wrong kind."""


def substring_similarity(a: str, b: str) -> float:
    """Default label similarity: 1 for equal labels, 0.8 when one contains the other, else token Jaccard.

    Case and repeated spaces are ignored (``"Rain  Boots"`` equals ``"rain boots"``).
    """
    x, y = _normalise(a), _normalise(b)
    if not x or not y:
        return 0.0
    if x == y:
        return 1.0
    if x in y or y in x:
        return 0.8
    tx, ty = set(x.split()), set(y.split())
    return len(tx & ty) / len(tx | ty)


@dataclass(frozen=True)
class SceneGraphParams:
    """Parameters of data association and relations.

    Attributes:
        merge_radius_m: largest horizontal distance between an observation and a node centroid for
            them to be one object, metres.
        min_label_similarity: least label similarity (0..1) for an observation to join a node, and
            for a prompt to match a node's prompt in :meth:`SceneGraph.candidates`.
        next_to_m: largest horizontal centroid distance of a ``next_to`` relation, metres.
        on_footprint_m: horizontal radius of an object's footprint for the ``on`` relation when its
            size is unknown, metres.
        on_min_height_m: least height of A's centroid above B's for "A on B", metres.
        on_max_height_m: largest height of A's centroid above B's for "A on B", metres.
        min_confidence: detections below this confidence (0..1) are ignored.
    """

    merge_radius_m: float = 0.6
    min_label_similarity: float = 0.5
    next_to_m: float = 1.0
    on_footprint_m: float = 0.4
    on_min_height_m: float = 0.05
    on_max_height_m: float = 1.5
    min_confidence: float = 0.0

    def __post_init__(self) -> None:
        for name in ("merge_radius_m", "next_to_m", "on_footprint_m"):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"{name} must be > 0 m, got {getattr(self, name)}")
        if not 0.0 <= self.min_label_similarity <= 1.0:
            raise ValueError(f"min_label_similarity must be in [0, 1], got {self.min_label_similarity}")
        if not 0.0 <= self.min_confidence <= 1.0:
            raise ValueError(f"min_confidence must be in [0, 1], got {self.min_confidence}")
        if not 0.0 <= self.on_min_height_m < self.on_max_height_m:
            raise ValueError("need 0 <= on_min_height_m < on_max_height_m")


@dataclass(frozen=True)
class ObjectNode:
    """One object as memory holds it.

    Attributes:
        node_id: ``obj_<n>``.
        label: the prompt with the highest score so far (what the detector thinks it is).
        centroid: ``(x, y, z)`` confidence-weighted mean of the observations, map frame, metres.
        confidence: highest detection score of any observation, 0..1.
        best_pose: robot pose at the best (highest-scoring) observation; for an object known before
            it was seen (:meth:`SceneGraph.add_known_object`), its own position until it is first
            seen, then the pose of that first sighting.
        best_image_id: image-memory id of the best view, or None.
        best_time: capture time of the best view, seconds.
        observations: number of observations merged into the node.
        caption: caption of the best-scoring observation that had one, ``""`` if none yet.
        attributes: measured attributes of that observation (``{"color": "yellow"}``).
        status: lifecycle status.
        prompt_scores: best score per detector prompt, 0..1.
        weight: sum of the observation weights (confidences) behind the centroid.
        caption_score: score of the observation the caption came from.
        rejected_for: names of the targets this node was rejected for.
        last_seen_pose: robot pose at the latest observation (None for a known object never seen).
        last_seen_time: capture time of the latest observation, seconds (-inf if never seen).
    """

    node_id: str
    label: str
    centroid: tuple[float, float, float]
    confidence: float
    best_pose: Pose2D
    best_image_id: str | None = None
    best_time: float = 0.0
    observations: int = 1
    caption: str = ""
    attributes: dict[str, str] = field(default_factory=dict)
    status: ObjectStatus = ObjectStatus.CANDIDATE
    prompt_scores: dict[str, float] = field(default_factory=dict)
    weight: float = 0.0
    caption_score: float = 0.0
    rejected_for: tuple[str, ...] = ()
    last_seen_pose: Pose2D | None = None
    last_seen_time: float = -math.inf

    @property
    def xy(self) -> tuple[float, float]:
        """Horizontal centroid ``(x, y)``, metres."""
        return (self.centroid[0], self.centroid[1])


@dataclass(frozen=True)
class RoomNode:
    """One room as memory holds it.

    Attributes:
        node_id: ``room_<n>``.
        label: the room type the reasoner inferred (``"kitchen"``), or ``"room"``.
        mask_label: the room's value in the segmentation's label image (the mask reference).
        centroid_xy: mean position of the room's cells, map frame, metres.
        area_m2: area of the mask, square metres.
    """

    node_id: str
    label: str
    mask_label: int
    centroid_xy: tuple[float, float]
    area_m2: float


STATUS_COLOURS: dict[ObjectStatus, tuple[int, int, int]] = {
    ObjectStatus.CANDIDATE: (250, 190, 0),
    ObjectStatus.VERIFIED: (40, 180, 70),
    ObjectStatus.REJECTED: (220, 50, 50),
    ObjectStatus.REPORTED: (40, 110, 240),
}
"""RGB colour of an object node per status, for viewers."""
ROOM_COLOUR: tuple[int, int, int] = (150, 150, 150)
"""RGB colour of room nodes, for viewers."""


@dataclass(frozen=True, eq=False)
class SceneGraphDrawing:
    """The scene graph as a viewer (the rerun recorder) draws it.

    Attributes:
        node_ids: one id per node.
        kinds: ``"object"`` or ``"room"`` per node.
        positions: ``(N, 3)`` map-frame positions, metres.
        labels: text per node (objects: label, confidence and status; rooms: label).
        colors: ``(N, 3)`` uint8 RGB per node.
        edges: ``(M, 2)`` node indices ``(from, to)``.
        edge_relations: relation per edge (``contains``, ``on``, ``next_to``).
    """

    node_ids: tuple[str, ...]
    kinds: tuple[str, ...]
    positions: npt.NDArray[np.float64]
    labels: tuple[str, ...]
    colors: npt.NDArray[np.uint8]
    edges: npt.NDArray[np.int64]
    edge_relations: tuple[str, ...]

    def segments(self) -> npt.NDArray[np.float64]:
        """``(M, 2, 3)`` start and end position of every edge, metres."""
        result: npt.NDArray[np.float64] = self.positions[self.edges]
        return result


@dataclass(frozen=True)
class _Observation:
    """The detections of one mask in one frame (one physical object answering several prompts)."""

    detections: tuple[Detection, ...]

    @property
    def best(self) -> Detection:
        return max(self.detections, key=lambda d: d.confidence)

    @property
    def prompts(self) -> list[str]:
        return [d.prompt for d in self.detections]

    @property
    def frame(self) -> tuple[str, float]:
        return (self.best.camera, self.best.t)


class SceneGraph:
    """Object and room nodes with their relations.

    Args:
        params: association and relation parameters.
        similarity: label similarity function, 0..1 (default :func:`substring_similarity`).
    """

    def __init__(
        self, params: SceneGraphParams | None = None, similarity: LabelSimilarity | None = None
    ) -> None:
        self.params = params if params is not None else SceneGraphParams()
        self.similarity: LabelSimilarity = similarity if similarity is not None else substring_similarity
        self._similarity_memo: dict[tuple[str, str], float] = {}
        self._graph = nx.DiGraph()
        self._next_object = 1
        self._next_room = 1
        self._segmentation: RoomSegmentation | None = None

    # ------------------------------------------------------------------ queries

    @property
    def graph(self) -> nx.DiGraph:
        """The underlying networkx graph (read it; change it only through this class)."""
        return self._graph

    @property
    def segmentation(self) -> RoomSegmentation | None:
        """The room segmentation the room nodes refer to, or None."""
        return self._segmentation

    def objects(self) -> list[ObjectNode]:
        """Every object node, in creation order."""
        return [data["node"] for _, data in self._graph.nodes(data=True) if data["kind"] == "object"]

    def rooms(self) -> list[RoomNode]:
        """Every room node, in id order."""
        return [data["node"] for _, data in self._graph.nodes(data=True) if data["kind"] == "room"]

    def object(self, node_id: str) -> ObjectNode:
        """The object node ``node_id``.

        Raises:
            SceneGraphError: no such object node.
        """
        data = self._graph.nodes.get(node_id)
        if data is None or data["kind"] != "object":
            raise SceneGraphError(f"no object node {node_id!r}")
        node: ObjectNode = data["node"]
        return node

    def room(self, node_id: str) -> RoomNode:
        """The room node ``node_id``.

        Raises:
            SceneGraphError: no such room node.
        """
        data = self._graph.nodes.get(node_id)
        if data is None or data["kind"] != "room":
            raise SceneGraphError(f"no room node {node_id!r}")
        node: RoomNode = data["node"]
        return node

    def room_of(self, node_id: str) -> RoomNode | None:
        """The room containing object ``node_id``, or None when it lies in no room."""
        self.object(node_id)
        for pred in self._graph.predecessors(node_id):
            if self._graph.edges[pred, node_id]["relation"] == Relation.CONTAINS:
                return self.room(pred)
        return None

    def related(self, node_id: str, relation: Relation | str) -> list[ObjectNode]:
        """Objects ``other`` with an edge ``node_id -relation-> other`` (for ``on``: what it stands on)."""
        self.object(node_id)
        rel = Relation(relation)
        return [
            self.object(succ)
            for succ in self._graph.successors(node_id)
            if self._graph.edges[node_id, succ]["relation"] == rel
        ]

    def neighbours(self, node_id: str) -> list[str]:
        """Readable neighbourhood of an object, for the verifier: ``"on <label>"``, ``"next to <label>"``,
        ``"under <label>"``, and ``"in <room label>"``."""
        self.object(node_id)
        words: list[str] = []
        for succ in self._graph.successors(node_id):
            relation = self._graph.edges[node_id, succ]["relation"]
            label = self.object(succ).label
            words.append(f"on {label}" if relation == Relation.ON else f"next to {label}")
        for pred in self._graph.predecessors(node_id):
            relation = self._graph.edges[pred, node_id]["relation"]
            if relation == Relation.ON:
                words.append(f"under {self.object(pred).label}")
            elif relation == Relation.CONTAINS:
                words.append(f"in {self.room(pred).label}")
        return sorted(set(words))

    def ground(self, subject: str, relation: Relation | str, anchor: str) -> list[ObjectNode]:
        """Objects like ``subject`` standing in ``relation`` to an object like ``anchor``.

        ``ground("box", "on", "black table")`` finds boxes on a node labelled (or captioned)
        like a black table. Best-matching subjects first.
        """
        rel = Relation(relation)
        found: list[tuple[float, str, ObjectNode]] = []
        for node in self.objects():
            subject_score = self._relevance(node, [subject])
            if subject_score <= 0.0:
                continue
            if rel == Relation.CONTAINS:
                room = self.room_of(node.node_id)
                hits = (
                    room is not None
                    and self.similarity(anchor, room.label) >= self.params.min_label_similarity
                )
            else:
                hits = any(self._describes(anchor, other) for other in self.related(node.node_id, rel))
            if hits:
                found.append((-subject_score, node.node_id, node))
        return [node for _, _, node in sorted(found, key=lambda item: (item[0], item[1]))]

    def candidates(
        self,
        prompts: str | Sequence[str],
        k: int | None = None,
        *,
        exclude: Iterable[ObjectStatus | str] = (ObjectStatus.REJECTED, ObjectStatus.REPORTED),
        target: str | None = None,
    ) -> list[ObjectNode]:
        """The symbolic filter order: object nodes by their best detection score for ``prompts``.

        A node's score for one prompt ``p`` is its own score for ``p`` when the detector was asked
        ``p`` about it (that answer is the evidence, even when low); otherwise the highest
        ``prompt_scores[q] * similarity(p, q)`` over its prompts ``q`` similar enough
        (``min_label_similarity``). The node's score is the best over ``prompts``; nodes scoring 0
        are left out.

        Args:
            prompts: one prompt, or the target's prompts.
            k: keep the first ``k`` (all when None).
            exclude: statuses to leave out. A node rejected only for other targets is kept
                when ``target`` is given (``rejected`` then means "rejected for this target").
            target: the target name the filter runs for.

        Returns:
            Nodes, best first (ties by node id).
        """
        wanted = [prompts] if isinstance(prompts, str) else list(prompts)
        excluded = {ObjectStatus(s) for s in exclude}
        scored: list[tuple[float, str, ObjectNode]] = []
        for node in self.objects():
            if self._excluded(node, excluded, target):
                continue
            score = self._relevance(node, wanted)
            if score > 0.0:
                scored.append((-score, node.node_id, node))
        scored.sort(key=lambda item: (item[0], item[1]))
        ordered = [node for _, _, node in scored]
        return ordered if k is None else ordered[:k]

    def relevance(self, node_id: str, prompts: str | Sequence[str]) -> float:
        """The score :meth:`candidates` orders ``node_id`` by for ``prompts`` (0..1)."""
        wanted = [prompts] if isinstance(prompts, str) else list(prompts)
        return self._relevance(self.object(node_id), wanted)

    # ------------------------------------------------------------------ updates

    def integrate(
        self,
        detections: Sequence[Detection],
        robot_pose: Pose2D,
        image_id_fn: ImageIdFn | None = None,
    ) -> list[str]:
        """Merge one batch of detections (taken at ``robot_pose``) into the object nodes.

        Args:
            detections: detections of one or more frames.
            robot_pose: the robot pose when they were taken (map frame); it becomes the best-view
                pose of every node whose best view they improve.
            image_id_fn: called as ``image_id_fn(node_id, detection)`` when ``detection`` becomes
                the node's best view; its return value is stored as the best-view image id.

        Returns:
            Ids of the nodes created or updated, in the order first touched.
        """
        observations = _group(d for d in detections if d.confidence >= self.params.min_confidence)
        observations.sort(key=lambda o: (-o.best.confidence, o.frame))
        touched: list[str] = []
        claimed: dict[tuple[str, float], set[str]] = {}
        for obs in observations:
            taken = claimed.setdefault(obs.frame, set())
            node_id = self._associate(obs, taken)
            if node_id is None:
                node_id = self._create(obs, robot_pose, image_id_fn)
            else:
                self._merge(node_id, obs, robot_pose, image_id_fn)
            taken.add(node_id)
            if node_id not in touched:
                touched.append(node_id)
        for node_id in touched:
            self._update_room_edge(node_id)
            self._update_relations(node_id)
        return touched

    def add_known_object(
        self,
        label: str,
        centroid: tuple[float, float, float],
        caption: str = "",
        confidence: float = 1.0,
        weight: float = KNOWN_OBJECT_WEIGHT,
    ) -> str:
        """Add an object known before it is seen (a prior map, the benchmark's ``oracle``).

        Args:
            label: its name; also its one prompt, scored ``confidence``.
            centroid: ``(x, y, z)`` map frame, metres.
            caption: its description, as a close-up caption would give it.
            confidence: 0..1.
            weight: the weight of the known position against later observations merged into the
                node (each weighs its confidence); the default keeps the known position.

        Returns:
            The new node's id.

        Raises:
            ValueError: an empty label, a confidence outside 0..1 or a non-positive weight.
        """
        if not label.strip():
            raise ValueError("add_known_object: the label is empty")
        if not 0.0 <= confidence <= 1.0 or not weight > 0.0:
            raise ValueError(
                f"add_known_object: need confidence in 0..1 and weight > 0, got {confidence}, {weight}"
            )
        node_id = f"obj_{self._next_object}"
        self._next_object += 1
        x, y, z = (float(v) for v in centroid)
        node = ObjectNode(
            node_id=node_id,
            label=label,
            centroid=(x, y, z),
            confidence=float(confidence),
            best_pose=Pose2D(x, y, 0.0),
            observations=0,
            caption=caption,
            prompt_scores={label: float(confidence)},
            weight=float(weight),
            caption_score=float(confidence) if caption else 0.0,
        )
        self._graph.add_node(node_id, kind="object", node=node)
        self._update_room_edge(node_id)
        self._update_relations(node_id)
        return node_id

    def set_status(self, node_id: str, status: ObjectStatus | str, target: str | None = None) -> ObjectNode:
        """Set the lifecycle status of an object node.

        Args:
            node_id: the object node.
            status: the new status.
            target: for ``rejected``: the target it was rejected for (kept in ``rejected_for``,
                so the node can still be a candidate for another target).

        Returns:
            The updated node.

        Raises:
            SceneGraphError: no such object node.
        """
        node = self.object(node_id)
        new_status = ObjectStatus(status)
        rejected_for = node.rejected_for
        if new_status == ObjectStatus.REJECTED and target is not None and target not in rejected_for:
            rejected_for = (*rejected_for, target)
        updated = replace(node, status=new_status, rejected_for=rejected_for)
        self._graph.nodes[node_id]["node"] = updated
        return updated

    def set_caption(self, node_id: str, caption: str) -> ObjectNode:
        """Replace an object's caption (a reasoner's description of its best view)."""
        node = replace(self.object(node_id), caption=caption)
        self._graph.nodes[node_id]["node"] = node
        return node

    def set_rooms(self, segmentation: RoomSegmentation, label_room: RoomLabeller | None = None) -> list[str]:
        """Replace the room nodes with ``segmentation``'s rooms and rebuild the inclusion edges.

        A new room that overlaps a previous one (IoU >= 0.5, same grid) keeps its id and label,
        so room ids stay stable as the map grows.

        Args:
            segmentation: the rooms of the current map.
            label_room: the reasoner's namer; when given, rooms are (re)named from the objects
                they contain (:func:`memory.rooms.label_rooms`).

        Returns:
            The room node ids, by mask label.
        """
        previous = self._segmentation
        old_rooms = {room.mask_label: room for room in self.rooms()}
        matched = match_rooms(previous, segmentation) if previous is not None else {}
        for room in old_rooms.values():
            self._graph.remove_node(room.node_id)
        self._segmentation = segmentation
        room_ids: list[str] = []
        for region in segmentation.regions:
            old = old_rooms.get(matched[region.room_id]) if region.room_id in matched else None
            if old is not None:
                node_id, label = old.node_id, old.label
            else:
                node_id, label = f"room_{self._next_room}", UNLABELLED_ROOM
                self._next_room += 1
            room = RoomNode(node_id, label, region.room_id, region.centroid_xy, region.area_m2)
            self._graph.add_node(node_id, kind="room", node=room)
            room_ids.append(node_id)
        for node in self.objects():
            self._update_room_edge(node.node_id)
        if label_room is not None:
            self.label_rooms(label_room)
        return room_ids

    def label_rooms(self, label_room: RoomLabeller) -> dict[str, str]:
        """Name every room from its contained objects' labels with the reasoner's ``label_room``.

        Returns:
            ``room node id -> label``.
        """
        if self._segmentation is None:
            return {}
        objects = [(node.label, node.xy[0], node.xy[1]) for node in self.objects()]
        by_mask = label_rooms(self._segmentation, objects, label_room)
        result: dict[str, str] = {}
        for room in self.rooms():
            label = by_mask.get(room.mask_label, room.label)
            self._graph.nodes[room.node_id]["node"] = replace(room, label=label)
            result[room.node_id] = label
        return result

    # ------------------------------------------------------------------ export

    def summary(
        self, targets: Mapping[str, Sequence[str]] | None = None, explored_fraction: float | None = None
    ) -> dict[str, Any]:
        """The memory as the task planner reads it (``executive.plan.MemorySummary`` fields).

        Args:
            targets: ``target name -> prompts``; each object's ``target`` is the target whose
                prompts score it highest (None when none matches).
            explored_fraction: known share of the map, 0..1, included when given.

        Returns:
            ``{"objects": [{"node_id", "label", "caption", "confidence", "status", "target",
            "room", "position", "best_view_pose", "best_view_image"}...], "rooms": [{"room_id",
            "label"}...]}`` (plain JSON types).
        """
        objects = []
        for node in self.objects():
            room = self.room_of(node.node_id)
            objects.append(
                {
                    "node_id": node.node_id,
                    "label": node.label,
                    "caption": node.caption,
                    "confidence": float(node.confidence),
                    "status": node.status.value,
                    "target": self._best_target(node, targets) if targets else None,
                    "room": room.node_id if room is not None else None,
                    "position": [float(node.centroid[0]), float(node.centroid[1])],
                    "best_view_pose": [
                        float(node.best_pose.x),
                        float(node.best_pose.y),
                        float(node.best_pose.yaw),
                    ],
                    "best_view_image": node.best_image_id,
                }
            )
        result: dict[str, Any] = {
            "objects": objects,
            "rooms": [{"room_id": room.node_id, "label": room.label} for room in self.rooms()],
        }
        if explored_fraction is not None:
            result["explored_fraction"] = float(explored_fraction)
        return result

    def drawing(self) -> SceneGraphDrawing:
        """What a viewer needs to draw the graph: node positions, labels, colours, edges.

        Objects sit at their centroid and are coloured by status (:data:`STATUS_COLOURS`); rooms
        sit at their centroid at ``z = 0`` in :data:`ROOM_COLOUR`. A ``next_to`` pair is drawn once.
        """
        ids: list[str] = []
        positions: list[tuple[float, float, float]] = []
        labels: list[str] = []
        colours: list[tuple[int, int, int]] = []
        kinds: list[str] = []
        for node_id, data in self._graph.nodes(data=True):
            node = data["node"]
            ids.append(node_id)
            kinds.append(data["kind"])
            if isinstance(node, ObjectNode):
                positions.append(node.centroid)
                labels.append(f"{node.label} ({node.confidence:.2f}, {node.status.value})")
                colours.append(STATUS_COLOURS[node.status])
            else:
                positions.append((node.centroid_xy[0], node.centroid_xy[1], 0.0))
                labels.append(node.label)
                colours.append(ROOM_COLOUR)
        index = {node_id: i for i, node_id in enumerate(ids)}
        edges: list[tuple[int, int]] = []
        relations: list[str] = []
        for u, v, data in self._graph.edges(data=True):
            relation = Relation(data["relation"])
            if relation == Relation.NEXT_TO and u > v:
                continue
            edges.append((index[u], index[v]))
            relations.append(relation.value)
        return SceneGraphDrawing(
            node_ids=tuple(ids),
            kinds=tuple(kinds),
            positions=np.array(positions, dtype=np.float64).reshape(-1, 3),
            labels=tuple(labels),
            colors=np.array(colours, dtype=np.uint8).reshape(-1, 3),
            edges=np.array(edges, dtype=np.int64).reshape(-1, 2),
            edge_relations=tuple(relations),
        )

    def to_dict(self) -> dict[str, Any]:
        """Every node, edge and counter as plain JSON types (room masks are not included: see
        :mod:`memory.persistence`)."""
        nodes: list[dict[str, Any]] = []
        for _, data in self._graph.nodes(data=True):
            node = data["node"]
            if isinstance(node, ObjectNode):
                nodes.append(_object_to_dict(node))
            else:
                nodes.append(_room_to_dict(node))
        edges = [[u, v, str(data["relation"])] for u, v, data in self._graph.edges(data=True)]
        return {
            "format": FORMAT_NAME,
            "version": FORMAT_VERSION,
            "params": {name: getattr(self.params, name) for name in SceneGraphParams.__dataclass_fields__},
            "next_object": self._next_object,
            "next_room": self._next_room,
            "nodes": nodes,
            "edges": edges,
        }

    def to_json(self) -> str:
        """:meth:`to_dict` as JSON text (floats round-trip exactly)."""
        return json.dumps(self.to_dict(), sort_keys=True)

    @classmethod
    def from_dict(
        cls,
        data: Mapping[str, Any],
        similarity: LabelSimilarity | None = None,
        segmentation: RoomSegmentation | None = None,
    ) -> SceneGraph:
        """Rebuild a graph written by :meth:`to_dict`.

        Args:
            data: the dict.
            similarity: label similarity to use (functions are not serialised).
            segmentation: the room segmentation the room nodes refer to, if saved separately.

        Raises:
            ValueError: the data is not a scene graph of a known version, or is malformed.
        """
        if not isinstance(data, Mapping) or data.get("format") != FORMAT_NAME:
            raise ValueError(f"not a {FORMAT_NAME} document")
        if data.get("version") != FORMAT_VERSION:
            raise ValueError(f"unsupported {FORMAT_NAME} version {data.get('version')!r}")
        try:
            graph = cls(SceneGraphParams(**data["params"]), similarity)
            graph._next_object = int(data["next_object"])
            graph._next_room = int(data["next_room"])
            for item in data["nodes"]:
                if item["kind"] == "object":
                    obj = _object_from_dict(item)
                    graph._graph.add_node(obj.node_id, kind="object", node=obj)
                elif item["kind"] == "room":
                    room = _room_from_dict(item)
                    graph._graph.add_node(room.node_id, kind="room", node=room)
                else:
                    raise ValueError(f"unknown node kind {item['kind']!r}")
            for u, v, relation in data["edges"]:
                if u not in graph._graph or v not in graph._graph:
                    raise ValueError(f"edge {u!r} -> {v!r} names a missing node")
                graph._graph.add_edge(u, v, relation=Relation(relation))
        except (KeyError, TypeError) as exc:
            raise ValueError(f"malformed {FORMAT_NAME} document: {exc!r}") from exc
        graph._segmentation = segmentation
        return graph

    @classmethod
    def from_json(
        cls,
        text: str,
        similarity: LabelSimilarity | None = None,
        segmentation: RoomSegmentation | None = None,
    ) -> SceneGraph:
        """Rebuild a graph from :meth:`to_json` text (see :meth:`from_dict`)."""
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise ValueError(f"not JSON: {exc}") from exc
        return cls.from_dict(data, similarity, segmentation)

    # ------------------------------------------------------------------ internals

    def _relevance(self, node: ObjectNode, prompts: Sequence[str]) -> float:
        asked = {_normalise(q): score for q, score in node.prompt_scores.items()}
        best = 0.0
        for prompt in prompts:
            exact = asked.get(_normalise(prompt))
            if exact is not None:
                best = max(best, exact)
                continue
            for seen, score in node.prompt_scores.items():
                sim = self._similar(prompt, seen)
                if sim >= self.params.min_label_similarity:
                    best = max(best, score * sim)
        return best

    def _similar(self, a: str, b: str) -> float:
        """``self.similarity(a, b)``, memoised: label similarities are pure and asked every tick."""
        key = (a, b)
        value = self._similarity_memo.get(key)
        if value is None:
            if len(self._similarity_memo) >= _SIMILARITY_MEMO_SIZE:
                self._similarity_memo.clear()
            value = self.similarity(a, b)
            self._similarity_memo[key] = value
        return value

    def _describes(self, phrase: str, node: ObjectNode) -> bool:
        """Whether ``phrase`` (``"black table"``) fits the node's label, caption and colour.

        Lexical on purpose: every word of the phrase must occur in the node's description, or
        the description must be lexically close (:func:`substring_similarity`). Text embeddings
        rate "black table" and "white table" alike, which is what grounding must tell apart.
        """
        description = " ".join([node.attributes.get("color", ""), node.label, node.caption]).strip()
        if set(phrase.lower().split()) <= set(description.lower().split()):
            return True
        return substring_similarity(phrase, node.caption or node.label) >= self.params.min_label_similarity

    @staticmethod
    def _excluded(node: ObjectNode, excluded: set[ObjectStatus], target: str | None) -> bool:
        if node.status not in excluded:
            return False
        if node.status == ObjectStatus.REJECTED and target is not None and node.rejected_for:
            return target in node.rejected_for
        return True

    def _best_target(self, node: ObjectNode, targets: Mapping[str, Sequence[str]]) -> str | None:
        scored = [(self._relevance(node, list(prompts)), name) for name, prompts in targets.items()]
        scored = [item for item in scored if item[0] > 0.0]
        if not scored:
            return None
        return min(scored, key=lambda item: (-item[0], item[1]))[1]

    def _associate(self, obs: _Observation, taken: set[str]) -> str | None:
        best = obs.best
        x, y = best.centre_xyz[0], best.centre_xyz[1]
        choice: tuple[float, float, str] | None = None
        for node in self.objects():
            if node.node_id in taken:
                continue
            distance = math.hypot(node.centroid[0] - x, node.centroid[1] - y)
            if distance > self.params.merge_radius_m:
                continue
            sim = max(self._similar(p, q) for p in obs.prompts for q in node.prompt_scores)
            if sim < self.params.min_label_similarity:
                continue
            key = (-sim, distance, node.node_id)
            if choice is None or key < choice:
                choice = key
        return None if choice is None else choice[2]

    def _create(self, obs: _Observation, pose: Pose2D, image_id_fn: ImageIdFn | None) -> str:
        node_id = f"obj_{self._next_object}"
        self._next_object += 1
        best = obs.best
        captioned = _captioned(obs)
        scores: dict[str, float] = {}
        for det in obs.detections:
            scores[det.prompt] = max(scores.get(det.prompt, 0.0), float(det.confidence))
        node = ObjectNode(
            node_id=node_id,
            label=_top_prompt(scores),
            centroid=_xyz(best),
            confidence=float(best.confidence),
            best_pose=pose,
            best_time=float(best.t),
            caption=captioned.caption if captioned is not None else "",
            attributes=dict(captioned.attributes) if captioned is not None else {},
            prompt_scores=scores,
            weight=float(best.confidence),
            caption_score=float(captioned.confidence) if captioned is not None else 0.0,
            last_seen_pose=pose,
            last_seen_time=float(best.t),
        )
        if image_id_fn is not None:
            node = replace(node, best_image_id=image_id_fn(node_id, best))
        self._graph.add_node(node_id, kind="object", node=node)
        return node_id

    def _merge(self, node_id: str, obs: _Observation, pose: Pose2D, image_id_fn: ImageIdFn | None) -> None:
        node = self.object(node_id)
        best = obs.best
        w = float(best.confidence)
        total = node.weight + w
        # A zero-confidence history would divide by zero; the plain mean is the right limit then.
        a, b = (node.weight / total, w / total) if total > 0.0 else (0.5, 0.5)
        centroid = tuple(a * c + b * v for c, v in zip(node.centroid, _xyz(best), strict=True))
        scores = dict(node.prompt_scores)
        for det in obs.detections:
            scores[det.prompt] = max(scores.get(det.prompt, 0.0), float(det.confidence))
        changes: dict[str, Any] = {
            "centroid": (centroid[0], centroid[1], centroid[2]),
            "observations": node.observations + 1,
            "prompt_scores": scores,
            "label": _top_prompt(scores),
            "weight": total,
            "last_seen_pose": pose,
            "last_seen_time": float(best.t),
        }
        captioned = _captioned(obs)
        if captioned is not None and (not node.caption or captioned.confidence >= node.caption_score):
            changes.update(
                caption=captioned.caption,
                attributes=dict(captioned.attributes),
                caption_score=float(captioned.confidence),
            )
        better_view = best.confidence > node.confidence
        if better_view:
            changes.update(confidence=w, best_pose=pose, best_time=float(best.t))
        elif node.observations == 0:
            # A known object's first sighting: where it was seen from (its confidence stays).
            changes.update(best_pose=pose, best_time=float(best.t))
        node = replace(node, **changes)
        self._graph.nodes[node_id]["node"] = node
        if better_view and image_id_fn is not None:
            node = replace(node, best_image_id=image_id_fn(node_id, best))
            self._graph.nodes[node_id]["node"] = node

    def _update_room_edge(self, node_id: str) -> None:
        for pred in list(self._graph.predecessors(node_id)):
            if self._graph.edges[pred, node_id]["relation"] == Relation.CONTAINS:
                self._graph.remove_edge(pred, node_id)
        if self._segmentation is None:
            return
        node = self.object(node_id)
        mask_label = self._segmentation.room_at(node.centroid[0], node.centroid[1])
        if mask_label == 0:
            return
        for room in self.rooms():
            if room.mask_label == mask_label:
                self._graph.add_edge(room.node_id, node_id, relation=Relation.CONTAINS)
                return

    def _update_relations(self, node_id: str) -> None:
        for other in list(self._graph.successors(node_id)):
            if self._graph.edges[node_id, other]["relation"] != Relation.CONTAINS:
                self._graph.remove_edge(node_id, other)
        for other in list(self._graph.predecessors(node_id)):
            if self._graph.edges[other, node_id]["relation"] != Relation.CONTAINS:
                self._graph.remove_edge(other, node_id)
        node = self.object(node_id)
        for other in self.objects():
            if other.node_id == node_id:
                continue
            if self._is_on(node, other):
                self._graph.add_edge(node_id, other.node_id, relation=Relation.ON)
            elif self._is_on(other, node):
                self._graph.add_edge(other.node_id, node_id, relation=Relation.ON)
            elif math.dist(node.xy, other.xy) <= self.params.next_to_m:
                self._graph.add_edge(node_id, other.node_id, relation=Relation.NEXT_TO)
                self._graph.add_edge(other.node_id, node_id, relation=Relation.NEXT_TO)

    def _is_on(self, upper: ObjectNode, lower: ObjectNode) -> bool:
        dz = upper.centroid[2] - lower.centroid[2]
        if not self.params.on_min_height_m <= dz <= self.params.on_max_height_m:
            return False
        return math.dist(upper.xy, lower.xy) <= _footprint_radius(lower, self.params.on_footprint_m)


# ---------------------------------------------------------------------- helpers


@lru_cache(maxsize=65536)
def _normalise(text: str) -> str:
    return " ".join(text.lower().split())


def _group(detections: Iterable[Detection]) -> list[_Observation]:
    """Detections that share camera, time and box are one mask seen once (several prompts)."""
    groups: dict[tuple[str, float, tuple[int, int, int, int]], list[Detection]] = {}
    for det in detections:
        groups.setdefault((det.camera, det.t, det.bbox), []).append(det)
    return [_Observation(tuple(group)) for group in groups.values()]


def _xyz(det: Detection) -> tuple[float, float, float]:
    return (float(det.centre_xyz[0]), float(det.centre_xyz[1]), float(det.centre_xyz[2]))


def _top_prompt(scores: Mapping[str, float]) -> str:
    # Highest score; the first prompt seen wins ties (dicts keep insertion order).
    return max(scores.items(), key=lambda item: item[1])[0]


def _captioned(obs: _Observation) -> Detection | None:
    with_caption = [d for d in obs.detections if d.caption]
    return max(with_caption, key=lambda d: d.confidence) if with_caption else None


def _footprint_radius(node: ObjectNode, default: float) -> float:
    """Half the larger horizontal size from measured ``width_m``/``depth_m`` attributes, else ``default``."""
    sizes = []
    for key in ("width_m", "depth_m", "length_m"):
        try:
            sizes.append(float(node.attributes[key]))
        except (KeyError, ValueError):
            continue
    finite = [s for s in sizes if np.isfinite(s) and s > 0.0]
    return 0.5 * max(finite) if finite else default


def _object_to_dict(node: ObjectNode) -> dict[str, Any]:
    return {
        "kind": "object",
        "node_id": node.node_id,
        "label": node.label,
        "centroid": list(node.centroid),
        "confidence": node.confidence,
        "best_pose": [node.best_pose.x, node.best_pose.y, node.best_pose.yaw],
        "best_image_id": node.best_image_id,
        "best_time": node.best_time,
        "observations": node.observations,
        "caption": node.caption,
        "attributes": dict(node.attributes),
        "status": node.status.value,
        "prompt_scores": dict(node.prompt_scores),
        "weight": node.weight,
        "caption_score": node.caption_score,
        "rejected_for": list(node.rejected_for),
        "last_seen_pose": None
        if node.last_seen_pose is None
        else [node.last_seen_pose.x, node.last_seen_pose.y, node.last_seen_pose.yaw],
        "last_seen_time": node.last_seen_time if math.isfinite(node.last_seen_time) else None,
    }


def _object_from_dict(item: Mapping[str, Any]) -> ObjectNode:
    cx, cy, cz = (float(v) for v in item["centroid"])
    px, py, pyaw = (float(v) for v in item["best_pose"])
    last_pose = item.get("last_seen_pose")  # absent in files written before it was kept
    return ObjectNode(
        node_id=str(item["node_id"]),
        label=str(item["label"]),
        centroid=(cx, cy, cz),
        confidence=float(item["confidence"]),
        best_pose=Pose2D(px, py, pyaw),
        best_image_id=None if item["best_image_id"] is None else str(item["best_image_id"]),
        best_time=float(item["best_time"]),
        observations=int(item["observations"]),
        caption=str(item["caption"]),
        attributes={str(k): str(v) for k, v in item["attributes"].items()},
        status=ObjectStatus(item["status"]),
        prompt_scores={str(k): float(v) for k, v in item["prompt_scores"].items()},
        weight=float(item["weight"]),
        caption_score=float(item["caption_score"]),
        rejected_for=tuple(str(t) for t in item["rejected_for"]),
        last_seen_pose=None if last_pose is None else Pose2D(*(float(v) for v in last_pose)),
        last_seen_time=-math.inf if item.get("last_seen_time") is None else float(item["last_seen_time"]),
    )


def _room_to_dict(node: RoomNode) -> dict[str, Any]:
    return {
        "kind": "room",
        "node_id": node.node_id,
        "label": node.label,
        "mask_label": node.mask_label,
        "centroid_xy": list(node.centroid_xy),
        "area_m2": node.area_m2,
    }


def _room_from_dict(item: Mapping[str, Any]) -> RoomNode:
    cx, cy = (float(v) for v in item["centroid_xy"])
    return RoomNode(
        node_id=str(item["node_id"]),
        label=str(item["label"]),
        mask_label=int(item["mask_label"]),
        centroid_xy=(cx, cy),
        area_m2=float(item["area_m2"]),
    )
