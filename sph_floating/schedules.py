"""When side effects run: every N steps, every interval of simulated time, every N wall seconds.

Time intervals also tell the loop when their next time is, so steps land on them exactly.
"""

from __future__ import annotations

import math
import time


class IterationInterval:
    def __init__(self, every: int):
        self.every = every

    def due(self, sim) -> bool:
        return sim.step % self.every == 0

    def next_time(self) -> float:
        return math.inf


class TimeInterval:
    def __init__(self, interval: float, start: float):
        self.interval = interval
        self.start = start
        self.count = 1  # the initial state is written separately, at `start`

    def next_time(self) -> float:
        return self.start + self.count * self.interval

    def due(self, sim) -> bool:
        if sim.t >= self.next_time() - 1e-9 * max(1.0, abs(sim.t)):
            while self.next_time() <= sim.t + 1e-9 * max(1.0, abs(sim.t)):
                self.count += 1
            return True
        return False


class WallTimeInterval:
    def __init__(self, seconds: float):
        self.seconds = seconds
        self.last = time.perf_counter()

    def due(self, sim) -> bool:
        now = time.perf_counter()
        if now - self.last >= self.seconds:
            self.last = now
            return True
        return False

    def next_time(self) -> float:
        return math.inf
