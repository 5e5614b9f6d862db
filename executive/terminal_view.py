"""The live terminal view of a mission: the tree with statuses, the goal and its score terms,
map statistics, and recent events — redrawn in place on a TTY, printed periodically otherwise."""

from __future__ import annotations

import sys
from collections import deque
from typing import Any, TextIO

import py_trees
from rich.console import Console, Group
from rich.live import Live
from rich.panel import Panel
from rich.text import Text

from memory.occupancy import UNKNOWN
from trees.context import Goal, MissionContext
from trees.display import tree_text
from trees.keys import peek


class TerminalView:
    """A tick observer that shows the mission in the terminal.

    Args:
        title: the panel title (scene, instruction).
        refresh_s: on a TTY, redraw at most this often (mission seconds); off a TTY, print a
            snapshot this often.
        stream: where to write (stdout by default).
    """

    def __init__(self, title: str, refresh_s: float = 0.5, stream: TextIO | None = None) -> None:
        self.title = title
        self.stream = stream or sys.stdout
        self.console = Console(file=self.stream, highlight=False)
        self.live_mode = self.console.is_terminal
        self.refresh_s = refresh_s if self.live_mode else max(refresh_s, 20.0)
        self._live: Live | None = None
        self._last_t = -float("inf")
        self.events: deque[str] = deque(maxlen=6)

    def note(self, t: float, event: str, /, **data: Any) -> None:
        """Remember an event line for the 'recent events' panel."""
        brief = ", ".join(f"{k}={v}" for k, v in data.items() if not isinstance(v, list | dict))
        self.events.append(f"{t:7.1f}s {event} {brief}".rstrip())

    def on_tick(self, tick: int, ctx: MissionContext, root: py_trees.behaviour.Behaviour) -> None:
        """Redraw (or print) when the refresh period has passed."""
        t = ctx.clock.now()
        if t - self._last_t < self.refresh_s:
            return
        self._last_t = t
        view = self.render(tick, ctx, root)
        if self.live_mode:
            if self._live is None:
                self._live = Live(view, console=self.console, auto_refresh=False, transient=False)
                self._live.start()
            self._live.update(view, refresh=True)
        else:
            self.console.print(view)

    def render(self, tick: int, ctx: MissionContext, root: py_trees.behaviour.Behaviour) -> Group:
        """The panels for the current state."""
        grid = ctx.grid
        known_m2 = float((grid.state != UNKNOWN).sum()) * grid.resolution**2
        pose = ctx.pose
        status = Text(
            f"t={ctx.clock.now():7.1f} s  tick={tick}  "
            f"pose=({pose.x:6.2f}, {pose.y:6.2f}, {pose.yaw:+5.2f} rad)  explored={known_m2:7.1f} m²"
        )
        goal: Goal | None = peek(ctx.keys.goal)
        if goal is not None:
            terms = "  ".join(f"{k}={v:.3f}" for k, v in goal.terms.items())
            status.append(
                f"\ngoal {goal.kind.value} ({goal.xy[0]:.2f}, {goal.xy[1]:.2f}) "
                f"score={goal.score:.3f} {terms}"
            )
        panels = [
            Panel(status, title=self.title, border_style="cyan"),
            Panel(Text(tree_text(root)), title="behaviour tree", border_style="green"),
        ]
        if self.events:
            panels.append(Panel(Text("\n".join(self.events)), title="events", border_style="magenta"))
        return Group(*panels)

    def close(self) -> None:
        """Stop the live display, leaving the last frame on screen."""
        if self._live is not None:
            self._live.stop()
            self._live = None
