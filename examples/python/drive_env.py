"""Drives ooe.Env with a hand-written policy: fly toward the most open direction the depth image
shows, a little at a time, where the live map says the way is clear (else turn), until the
mission ends or all are found.

    PYTHONPATH=build/python python3 examples/python/drive_env.py scenarios/paper_maze.yaml
"""

import math
import sys

import numpy as np

import ooe


def policy(obs, rng, clearance_m=0.7):
    """The yaw of the depth image's most open window of columns, up to 1.5 m along it."""
    x, y, z, yaw = obs["pose"]
    depth = obs["depth"]
    h, w = depth.shape
    band = depth[h // 3: 2 * h // 3]                   # the rows at the vehicle's height
    free = np.where(band == 0, 4.0, band).min(axis=0)  # no return: beyond the 4 m range
    k = w // 8                                          # a window as wide as the vehicle
    window = np.array([free[max(0, c - k):c + k + 1].min() for c in range(w)])
    col = int(np.argmax(window + 0.05 * rng.random(w)))  # ties broken at random
    bearing = yaw + (0.5 - (col + 0.5) / w) * math.radians(80.0)
    for step in (1.5, 1.0, 0.5):
        # The segment checked against the live map: seen free and clear of the world.
        along = np.linspace(0.0, step, 6)[1:]
        pts = np.stack([x + along * math.cos(bearing), y + along * math.sin(bearing),
                        np.full(5, z)], axis=1)
        d = obs["map"].distance(pts)
        if np.all(np.nan_to_num(d, nan=0.0) >= clearance_m):
            return [x + step * math.cos(bearing), y + step * math.sin(bearing), z, bearing]
    return [x, y, z, yaw + math.pi / 2]  # boxed in: turn


def main(path, seed=1):
    env = ooe.Env(path, seed=seed, minutes=5)
    rng = np.random.default_rng(seed)
    obs, info = env.reset()
    total, steps = 0.0, 0
    lo, hi = np.array(env.action_space["low"][:3]), np.array(env.action_space["high"][:3])
    while True:
        a = policy(obs, rng)
        a[:3] = np.clip(a[:3], lo + 0.1, hi - 0.1).tolist()
        obs, reward, terminated, truncated, info = env.step(a)
        total += reward
        steps += 1
        if terminated or truncated:
            break
    found = [f["id"] for f in info["found"] if f["time_s"] is not None]
    print(f"{steps} steps, {info['time_s']:.0f} s simulated, reward {total:.1f}, "
          f"coverage {100 * info['coverage']:.1f} %, found {found}, status {info['status']}"
          f"{': ' + info['message'] if info['message'] else ''}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "scenarios/paper_maze.yaml")
