"""A nearest-frontier explorer written in Python, registered as the planner "py_frontier".

Each step: the map's frontier voxels (unknown, beside observed free space) near the flight height;
a breadth-first search over a lattice at the vehicle's height through space the map has seen free
and clear of the world (ESDF); the nearest lattice point within reach_m of a frontier voxel is the
goal, flown along the search's path. On arrival it looks around in quarter turns. No reachable
frontier: None, and the trial ends exhausted.

    python3 -m ooe sweep experiments/python_frontier_sweep.yaml --out results/py   # python: [this]
    ooe.load_python("examples/python/nearest_frontier.py")                         # or in Python
"""

from collections import deque
import math

import numpy as np

import ooe


class NearestFrontier:
    def __init__(self, context):
        p = context["params"]
        self.pitch = p["lattice_m"]
        self.reach = p["reach_m"]
        self.clearance = context["collision_radius_m"] + p["margin_m"]
        self.lo = np.array(context["bounds_min"], dtype=float)
        self.hi = np.array(context["bounds_max"], dtype=float)
        self.floor = context["floor_m"]
        self.ceiling = context["ceiling_m"]
        self.band = p["band_m"]
        self.turns_left = 4  # Look around at the start.
        self.barred = []     # Goals reached and looked around from: not chosen again.

    def plan(self, step):
        x, y, z, yaw = step["pose"]
        if self.turns_left > 0:
            self.turns_left -= 1
            return {"waypoints": [x, y, z, yaw + math.pi / 2], "action": "rotate"}
        m = step["map"]
        zf = min(max(z, self.floor), self.ceiling)
        xs = np.arange(self.lo[0] + self.pitch / 2, self.hi[0], self.pitch)
        ys = np.arange(self.lo[1] + self.pitch / 2, self.hi[1], self.pitch)
        gx, gy = np.meshgrid(xs, ys, indexing="ij")
        pts = np.stack([gx.ravel(), gy.ravel(), np.full(gx.size, zf)], axis=1)
        d = m.distance(pts)
        free = (m.occupancy(pts) == 1) & (np.nan_to_num(d, nan=-1.0) >= self.clearance)
        free = free.reshape(gx.shape)
        # Frontier voxels near the camera's height (a look around resolves them), as lattice
        # cells within reach of them.
        f = m.frontier_voxels()
        f = f[np.abs(f[:, 2] - zf) <= self.band]
        if len(f) == 0:
            return None
        near = np.zeros(gx.shape, dtype=bool)
        r = int(math.ceil(self.reach / self.pitch))
        fi = np.floor((f[:, :2] - self.lo[:2]) / self.pitch).astype(int)
        for dx in range(-r, r + 1):
            for dy in range(-r, r + 1):
                if (dx * dx + dy * dy) * self.pitch ** 2 > self.reach ** 2:
                    continue
                i, j = fi[:, 0] + dx, fi[:, 1] + dy
                ok = (i >= 0) & (i < gx.shape[0]) & (j >= 0) & (j < gx.shape[1])
                near[i[ok], j[ok]] = True
        for b in self.barred:
            bi, bj = b
            near[max(bi - 2, 0):bi + 3, max(bj - 2, 0):bj + 3] = False
        # Breadth-first from the lattice cell of the vehicle (4-connected, straight moves only).
        start = (int((x - self.lo[0]) // self.pitch), int((y - self.lo[1]) // self.pitch))
        if not (0 <= start[0] < gx.shape[0] and 0 <= start[1] < gx.shape[1]):
            return None
        parent = {start: None}
        queue = deque([start])
        goal = None
        while queue:
            c = queue.popleft()
            if near[c] and c != start:
                goal = c
                break
            for n in ((c[0] + 1, c[1]), (c[0] - 1, c[1]), (c[0], c[1] + 1), (c[0], c[1] - 1)):
                if (0 <= n[0] < gx.shape[0] and 0 <= n[1] < gx.shape[1] and n not in parent
                        and free[n]):
                    parent[n] = c
                    queue.append(n)
        if goal is None:
            return None
        self.barred.append(goal)  # After the look around there, what it can see is seen.
        path = []
        c = goal
        while c is not None:
            path.append(c)
            c = parent[c]
        path.reverse()
        # Waypoints where the path turns, facing the way flown.
        corners = [path[i] for i in range(1, len(path))
                   if i == len(path) - 1 or
                   (path[i][0] - path[i - 1][0], path[i][1] - path[i - 1][1]) !=
                   (path[i + 1][0] - path[i][0], path[i + 1][1] - path[i][1])]
        out, px, py = [], x, y
        for i, j in corners:
            wx, wy = xs[i], ys[j]
            out.append([wx, wy, zf, math.atan2(wy - py, wx - px)])
            px, py = wx, wy
        self.turns_left = 4
        return {"waypoints": out, "action": "frontier"}


ooe.register_planner("py_frontier", NearestFrontier, params={
    "lattice_m": (0.4, "lattice pitch [m]", 0.1, 2.0),
    "reach_m": (1.0, "a goal lies this close to a frontier voxel [m]", 0.2, 4.0),
    "margin_m": (0.25, "clearance over the collision radius [m]", 0.0, 1.0),
    "band_m": (0.5, "frontier voxels this far above or below the flight height count [m]", 0.1,
               3.0),
})
