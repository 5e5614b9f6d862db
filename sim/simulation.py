"""The one-liner the executive uses: a scene's world, robot and clock, built and torn down together.

Cost of one simulated second, observing at the executive's 10 Hz (measured on the shared 2-core
dev machine, CPU time, default profiles, cameras on / off): ``spot`` about 20 / 3-5 ms, ``rover``
12-20 / 3-5 ms in ``apartment_1`` and ``apartment_2`` (wall time was 1-2x that while other jobs
shared the cores). To measure::

    import time, numpy as np
    from sim.simulation import Simulation
    for profile in ("spot", "rover"):
        with Simulation.create("apartment_1", profile) as sim:
            rng, (x0, y0, x1, y1) = np.random.default_rng(0), sim.scene.bounds
            cpu, n = time.process_time(), 0
            while sim.clock.now() < 60.0:
                if not sim.robot.is_following or n % 50 == 0:  # a new straight path every 5 s
                    here = [sim.robot.pose.x, sim.robot.pose.y]
                    sim.robot.follow_path(np.array([here, rng.uniform([x0, y0], [x1, y1])]))
                sim.robot.observe()
                sim.clock.sleep(0.1)
                n += 1
            print(profile, (time.process_time() - cpu) / 60.0 * 1e3, "ms per simulated second")
"""

from __future__ import annotations

import logging
from pathlib import Path
from types import TracebackType

import numpy as np

from memory.types import Pose2D
from sim.clock import SimClock
from sim.profiles import RobotProfile, get_profile
from sim.robot import SimRobot
from sim.scenes import Scene, load_scene
from sim.world import SimWorld
from skills.following import FollowerParams

log = logging.getLogger(__name__)


class Simulation:
    """A running simulation of one scene with one robot.

    Use :meth:`create`; close it (or use it as a context manager) to free the pybullet client.

    Attributes:
        scene: the scene.
        profile: the robot profile.
        world: the pybullet world.
        robot: the robot (``trees.protocols.Robot``).
        clock: the simulated clock (``trees.protocols.Clock``).
        seed: the seed the simulation was created with.
        rng: a generator seeded with ``seed``, for seeded sim-side randomness (sensor noise, detector).
    """

    def __init__(
        self,
        scene: Scene,
        profile: RobotProfile,
        world: SimWorld,
        robot: SimRobot,
        clock: SimClock,
        seed: int,
    ) -> None:
        self.scene = scene
        self.profile = profile
        self.world = world
        self.robot = robot
        self.clock = clock
        self.seed = seed
        self.rng = np.random.default_rng(seed)

    @classmethod
    def create(
        cls,
        scene: Scene | str | Path,
        profile: str | RobotProfile = "spot",
        seed: int = 0,
        *,
        start: Pose2D | None = None,
        cameras: bool = True,
        physics_dt: float = 0.05,
        follower: FollowerParams | None = None,
    ) -> Simulation:
        """Build the world, robot and clock for ``scene``.

        Args:
            scene: a :class:`Scene`, or a built-in scene name / scene file path (loaded with
                ``sim.scenes.load_scene``).
            profile: a profile name (``spot``, ``rover``) or a :class:`RobotProfile`.
            seed: seed of :attr:`rng`; the world itself is deterministic.
            start: the robot's start pose; defaults to ``scene.start``.
            cameras: False drops the profile's cameras (LiDAR-only, much faster).
            physics_dt: the clock's physics step, seconds.
            follower: path-follower parameters (default: capped at the profile's limits).

        Raises:
            sim.profiles.UnknownProfileError: for an unknown profile name.
            sim.scenes.SceneError: for a scene that does not load.
        """
        if not isinstance(scene, Scene):
            scene = load_scene(scene)
        prof = get_profile(profile) if isinstance(profile, str) else profile
        if not cameras:
            prof = prof.without_cameras()
        pose = start if start is not None else Pose2D(*scene.start)
        world = SimWorld(scene)
        try:
            robot = SimRobot(world, prof, pose, follower)
            clock = SimClock(world, robot, physics_dt)
        except Exception:
            world.close()
            raise
        log.debug("simulation of %s with %s, seed %d", scene.name, prof.name, seed)
        return cls(scene, prof, world, robot, clock, seed)

    def close(self) -> None:
        """Free the pybullet client (idempotent)."""
        self.world.close()

    def __enter__(self) -> Simulation:
        return self

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()
