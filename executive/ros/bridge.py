"""``vlnav sim-ros``: the pybullet simulation on ROS 2 topics, standing in for a robot and its stack.

It publishes what the CMU autonomy stack (or a Nav2 robot) would: ``/clock`` (the simulator is
the time source, so run the node with ``use_sim_time``), ``/state_estimation``
(nav_msgs/Odometry, ``map`` -> ``base_link``), ``/scan`` (sensor_msgs/LaserScan) and, with
cameras, ``/camera/<name>/color/image_raw``, ``/camera/<name>/depth/image_raw`` (``32FC1``
metres) and ``/camera/<name>/color/camera_info``. It drives the simulated robot toward the latest
``/way_point`` (PointStamped) or ``/goal_pose`` (PoseStamped), whichever came last.

Simulation-only topics (``executive.ros.sim_topics``), unless ``ground_truth_perception`` is off:
``/camera/<name>/segmentation`` (``32SC1``, the scene-object index each pixel shows, ``-1`` none)
beside each camera, and the latched ``/sim/scene_objects`` (``std_msgs/String`` JSON, the object
table those indices refer to). The node's in-process simulated detector reads both; a real robot
has neither, and with them off an external detector node does the perception.

Like the local planner under FAR (or Nav2's controller), the bridge plans its own collision-free
path to each new target, here on the scene's ground-truth obstacles with the project's
visibility-graph planner, and hands it to the simulated robot's ``follow_path``; a target it
cannot plan to is driven to in a straight line (the robot's collision checks still hold). A target
at the robot's position makes it stop.

Time: the simulation advances in steps of ``step_s`` simulated seconds, paced to
``real_time_factor`` simulated seconds per wall second; incoming commands are served between
steps. If the machine cannot keep up, the bridge runs as fast as it can (it never skips a step).
"""

from __future__ import annotations

import logging
import math
import threading
import time
from dataclasses import dataclass

import numpy as np
import rclpy
from geometry_msgs.msg import PointStamped, PoseStamped
from nav_msgs.msg import Odometry
from rclpy.context import Context
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.publisher import Publisher
from rosgraph_msgs.msg import Clock  # type: ignore[import-untyped]
from sensor_msgs.msg import CameraInfo, Image
from sensor_msgs.msg import LaserScan as LaserScanMsg
from std_msgs.msg import String

from executive.ros import conversions as conv
from executive.ros import ensure_ros_environment, qos
from executive.ros.sim_topics import SCENE_OBJECTS_TOPIC, camera_topics, scene_objects_to_json
from memory.occupancy import FREE, OCCUPIED, OccupancyGrid
from memory.types import CameraFrame
from sim.geometry import rasterize_obstacles
from sim.scenes import Scene
from sim.simulation import Simulation
from skills.planning import PlannerParams, VisibilityGraphPlanner

log = logging.getLogger(__name__)

# A new target closer than this to the current one is the same target (re-published), metres.
SAME_TARGET_M = 0.05
# When the bridge falls this far behind real time it stops trying to catch up, seconds of wall time.
MAX_LAG_S = 0.5


@dataclass(frozen=True)
class BridgeParams:
    """The simulator bridge.

    Attributes:
        scene: built-in scene name or scene file path.
        robot: robot profile (``spot`` or ``rover``).
        seed: simulation seed.
        cameras: render and publish the profile's cameras (slower; exploration needs none).
        real_time_factor: simulated seconds per wall second.
        step_s: simulated seconds between two ``/clock`` and odometry messages, seconds.
        scan_hz: LiDAR scan rate, Hz of simulated time.
        map_frame: the fixed frame.
        base_frame: the robot's body frame (odometry child frame, scan frame).
        odometry_topic: odometry out.
        scan_topic: scans out.
        way_point_topic: way points in (CMU stack / FAR convention).
        goal_pose_topic: goal poses in (Nav2 convention).
        plan_on_ground_truth: plan around the scene's obstacles to each target (else straight lines).
        planning_margin_m: clearance kept beyond the robot's radius when planning, metres (a path
            tangent to an obstacle would leave the robot scraping it).
        duration_s: stop after this much simulated time, seconds (``None``: run until stopped).
        ground_truth_perception: publish the segmentation images and the object table for the
            node's simulated detector (simulation-only topics).
    """

    scene: str
    robot: str = "spot"
    seed: int = 0
    cameras: bool = False
    real_time_factor: float = 1.0
    step_s: float = 0.05
    scan_hz: float = 10.0
    map_frame: str = "map"
    base_frame: str = "base_link"
    odometry_topic: str = "/state_estimation"
    scan_topic: str = "/scan"
    way_point_topic: str = "/way_point"
    goal_pose_topic: str = "/goal_pose"
    plan_on_ground_truth: bool = True
    planning_margin_m: float = 0.1
    duration_s: float | None = None
    ground_truth_perception: bool = True

    def __post_init__(self) -> None:
        for name in ("real_time_factor", "step_s", "scan_hz"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"BridgeParams.{name} must be > 0, got {value}")
        if self.duration_s is not None and not self.duration_s > 0:
            raise ValueError(f"BridgeParams.duration_s must be > 0 s, got {self.duration_s}")


def ground_truth_planner(
    scene: Scene, robot_radius_m: float, resolution_m: float = 0.1
) -> VisibilityGraphPlanner:
    """A planner over the scene's real obstacles (walls, furniture, objects): the local-planner stand-in."""
    x0, y0, x1, y1 = scene.bounds
    grid = OccupancyGrid.from_bounds(scene.bounds, resolution_m, margin_m=1.0)
    mask, _ = rasterize_obstacles(scene, resolution_m, origin=grid.origin, shape=grid.shape)
    grid.state[:] = FREE
    grid.state[mask] = OCCUPIED
    planner = VisibilityGraphPlanner(
        PlannerParams(robot_radius_m=robot_radius_m, goal_snap_radius_m=0.5, start_snap_radius_m=0.5)
    )
    planner.update(grid, None)
    log.debug("ground-truth planner over %s (%.0f x %.0f m)", scene.name, x1 - x0, y1 - y0)
    return planner


class SimBridge:
    """The simulation, its publishers and command subscriptions on one node.

    Args:
        params: what to simulate and how to publish it.
        context: the rclpy context (``None``: the default one, which must be initialised).

    Attributes:
        sim: the running simulation.
        node: the bridge's rclpy node (it uses wall time: it *is* the clock).
        targets_received: commands received.
        replans: paths handed to the simulated robot.
    """

    def __init__(self, params: BridgeParams, context: Context | None = None) -> None:
        ensure_ros_environment()
        self.params = params
        self.sim = Simulation.create(params.scene, params.robot, params.seed, cameras=params.cameras)
        try:
            clearance = self.sim.profile.radius_m + params.planning_margin_m
            self._planner = (
                ground_truth_planner(self.sim.scene, clearance) if params.plan_on_ground_truth else None
            )
            self.node = rclpy.create_node("vlnav_sim_bridge", context=context)
        except Exception:
            self.sim.close()
            raise
        node = self.node
        self._clock_pub = node.create_publisher(Clock, "/clock", qos.clock_qos())
        self._odom_pub = node.create_publisher(Odometry, params.odometry_topic, qos.bridge_sensor_qos())
        self._scan_pub = node.create_publisher(LaserScanMsg, params.scan_topic, qos.bridge_sensor_qos())
        self._camera_pubs: dict[str, tuple[Publisher, Publisher, Publisher]] = {}
        self._segmentation_pubs: dict[str, Publisher] = {}
        for cam in self.sim.robot.cameras:
            name = cam.spec.name
            topics = camera_topics(name)
            self._camera_pubs[name] = (
                node.create_publisher(Image, topics["color"], qos.bridge_sensor_qos()),
                node.create_publisher(Image, topics["depth"], qos.bridge_sensor_qos()),
                node.create_publisher(CameraInfo, topics["info"], qos.bridge_sensor_qos()),
            )
            if params.ground_truth_perception:
                self._segmentation_pubs[name] = node.create_publisher(
                    Image, topics["segmentation"], qos.bridge_sensor_qos()
                )
        if params.ground_truth_perception:
            self._objects_pub = node.create_publisher(String, SCENE_OBJECTS_TOPIC, qos.latched_state_qos())
            scene = self.sim.scene
            self._objects_pub.publish(String(data=scene_objects_to_json(scene.name, scene.objects)))
        node.create_subscription(PointStamped, params.way_point_topic, self._on_way_point, qos.command_qos())
        node.create_subscription(PoseStamped, params.goal_pose_topic, self._on_goal_pose, qos.command_qos())
        self._executor = SingleThreadedExecutor(context=context)
        self._executor.add_node(node)
        self._lock = threading.Lock()
        self._pending: tuple[float, float] | None = None
        self._target: tuple[float, float] | None = None
        self._scan_period = 1.0 / params.scan_hz
        self._next_scan = 0.0
        self.targets_received = 0
        self.replans = 0

    # ------------------------------------------------------------------ commands in
    def _on_way_point(self, msg: PointStamped) -> None:
        try:
            self._receive(conv.xy_from_point_stamped(msg))
        except conv.ConversionError as exc:
            log.warning("dropping way point: %s", exc)

    def _on_goal_pose(self, msg: PoseStamped) -> None:
        try:
            pose = conv.pose2d_from_pose_stamped(msg)
        except conv.ConversionError as exc:
            log.warning("dropping goal pose: %s", exc)
            return
        self._receive((pose.x, pose.y))

    def _receive(self, xy: tuple[float, float]) -> None:
        with self._lock:
            self._pending = xy
            self.targets_received += 1

    def _apply_command(self) -> None:
        """Hand a newly received target to the simulated robot (planned around real obstacles)."""
        with self._lock:
            xy, self._pending = self._pending, None
        if xy is None:
            return
        if self._target is not None and math.dist(xy, self._target) <= SAME_TARGET_M:
            return
        self._target = xy
        robot = self.sim.robot
        here = (robot.pose.x, robot.pose.y)
        path = np.array([here, xy], dtype=np.float64)
        if self._planner is not None:
            result = self._planner.plan(here, xy)
            if result.ok and len(result.path) >= 1:
                path = result.path
            else:
                log.debug("no ground-truth path to %s (%s); driving straight", xy, result.message)
        robot.follow_path(path)
        self.replans += 1

    # ------------------------------------------------------------------ the loop
    def publish_state(self) -> None:
        """Publish ``/clock`` and odometry now (simulated time), and a scan and camera frames when due."""
        t = self.sim.clock.now()
        robot = self.sim.robot
        self._clock_pub.publish(Clock(clock=conv.time_to_msg(t)))
        cmd = robot.last_command
        moving = robot.is_following and cmd is not None
        v, omega = (cmd.v_mps, cmd.omega_rps) if moving and cmd is not None else (0.0, 0.0)
        p = self.params
        self._odom_pub.publish(conv.pose_to_odometry(robot.pose, t, p.map_frame, p.base_frame, v, omega))
        if t + 1e-9 >= self._next_scan:
            self._next_scan = t + self._scan_period
            obs = robot.observe()
            self._scan_pub.publish(conv.laser_scan_to_msg(obs.scan, t, p.base_frame))
            for frame in obs.cameras:
                self._publish_camera(frame, t)

    def _publish_camera(self, frame: CameraFrame, t: float) -> None:
        color_pub, depth_pub, info_pub = self._camera_pubs[frame.name]
        optical = f"{frame.name}_optical_frame"
        segmentation_pub = self._segmentation_pubs.get(frame.name)
        if segmentation_pub is not None:
            segmentation_pub.publish(conv.segmentation_to_msg(frame.segmentation, t, optical))
        info_pub.publish(conv.camera_info_to_msg(frame.intrinsics, t, optical))
        color_pub.publish(conv.rgb_to_msg(frame.rgb, t, optical))
        depth_pub.publish(conv.depth_to_msg(frame.depth, t, optical))

    def step(self) -> None:
        """Serve the latest command, advance the simulation one step and publish."""
        self._apply_command()
        self.sim.clock.sleep(self.params.step_s)
        self.publish_state()

    def run(self, stop: threading.Event | None = None) -> None:
        """Step at the real-time factor until ``stop`` is set, ``duration_s`` passes or ROS shuts down."""
        stop = stop or threading.Event()
        p = self.params
        self.publish_state()
        wall0, sim0 = time.monotonic(), self.sim.clock.now()
        context = self.node.context
        while not stop.is_set() and context.ok():
            if p.duration_s is not None and self.sim.clock.now() >= p.duration_s:
                break
            self.step()
            deadline = wall0 + (self.sim.clock.now() - sim0) / p.real_time_factor
            now = time.monotonic()
            if now - deadline > MAX_LAG_S:
                wall0, sim0 = now, self.sim.clock.now()  # behind: do not try to catch up in a burst
                deadline = now
            while True:
                remaining = deadline - time.monotonic()
                try:
                    self._executor.spin_once(timeout_sec=max(remaining, 0.0))
                except ExternalShutdownException:  # Ctrl-C / SIGTERM shut the context down
                    return
                if remaining <= 0.0:
                    break

    def close(self) -> None:
        """Destroy the node and free the simulation (idempotent for the simulation)."""
        self._executor.shutdown(timeout_sec=1.0)
        self.node.destroy_node()
        self.sim.close()
