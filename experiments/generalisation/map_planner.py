#!/usr/bin/env python3
"""A reference without learning for the generalisation study: map what the depth camera shows,
plan on that map, walk the plan. It asks whether the hand-made rooms' failures are a matter of
finding the way round, which a map answers, rather than of seeing obstacles.

    PYTHONPATH=build/python build/venv/bin/python experiments/generalisation/map_planner.py \
        --episodes-file F [--episodes-file G ...] [--out runs/generalisation-map-planner] [--pitch-deg -45]

The agent has what the study's agents have: its position and heading (GPS + compass), the goal,
and the depth image of its camera (64 x 64, 90 degrees, 0.9 m high, pitched down like the final
agent's). Each step it back-projects the depth image into the world and marks every point between
5 cm and the agent's height (1 m) in a map of 4.5 cm cells; unseen floor counts as free. A move
of one grid cell is open unless the centre of a marked cell lies ahead of the agent and within its
radius of the move's path, or the move was tried and collided. A breadth-first search from the goal over the
open moves gives each cell its number of moves to the goal; the agent turns towards the
neighbour nearest the goal (ties: the way it faces) and moves when it faces it. With no way
known it turns right, to look. Every episode of each file is played under both collision rules,
as `hernav eval` plays it: <out>/<name>/episodes.csv and result.json, <name> the file's name.
A first step measures the map's eyes: in every room of the file, for --perception-poses random
poses (200), whether the move ahead is marked blocked from that pose's one depth image, against
what the simulator says when the move is made (perception.json).
"""
import argparse
import csv
import json
import math
import os
import sys
from collections import deque

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from peer_sb3 import play, read_episodes, summary  # noqa: E402  (the peer's way of playing a file)

GRID_M = 0.18       # sim.grid_size: one move
RADIUS_M = 0.15     # sim.agent_radius
HEIGHT_M = 1.0      # sim.agent_height
MARGIN_M = 0.0      # kept clear beyond the radius; a point counts by its cell's centre, up to 3.2 cm off
FINE = 4            # map cells per grid cell: 4.5 cm
RANGE_M = 2.5       # depth beyond this is not mapped
FLOOR_M = 0.05      # points below this are floor
HALF = 60           # grid cells mapped on each side of the start (10.8 m)
STEPS = [(0, 1), (-1, 0), (0, -1), (1, 0)]  # heading h's move in grid (x, z) cells: +z, -x, -z, +x
MOVE_AHEAD, TURN_LEFT, TURN_RIGHT = 0, 1, 2


def sweep_offsets(heading):
    """Map cells (fine units, relative to the grid cell the move starts from) whose centre lies
    ahead of the start and within the agent's radius and margin of the move's path: what the
    agent's body would sweep. Behind the start's centre nothing is hit (the agent stands there)."""
    dx, dz = STEPS[heading]
    reach = RADIUS_M + MARGIN_M
    span = int(math.ceil((reach + GRID_M) / (GRID_M / FINE))) + 1
    cell = GRID_M / FINE
    out = []
    for i in range(-span, span + 1):
        for j in range(-span, span + 1):
            # The cell centre's nearest point on the segment from (0, 0) to (dx, dz) grid cells.
            px, pz = (i + 0.5) * cell, (j + 0.5) * cell
            along = px * dx + pz * dz
            if along <= 0:
                continue
            t = min(along, GRID_M) / GRID_M
            qx, qz = px - t * dx * GRID_M, pz - t * dz * GRID_M
            if math.hypot(qx, qz) <= reach:
                out.append((i, j))
    return out


class DepthMap:
    """What the depth camera has shown this episode, in map cells around the start."""

    def __init__(self, start, pitch_deg, fov_deg, camera_m, width, height):
        self.start = np.asarray(start, dtype=np.float64)
        n = 2 * HALF * FINE + 1
        self.occupied = np.zeros((n, n), dtype=bool)
        self.collided = set()  # (grid i, grid j, heading) moves that collided
        # Each pixel's ray in the camera's frame (right, up, forward = 1): z-depth scales it.
        tan_v = math.tan(math.radians(fov_deg) / 2)
        tan_h = tan_v * width / height
        u = (2 * (np.arange(width) + 0.5) / width - 1) * tan_h
        v = (1 - 2 * (np.arange(height) + 0.5) / height) * tan_v  # row 0 is the top
        self.ray_right, self.ray_up = np.meshgrid(u, v)
        self.pitch = math.radians(pitch_deg)
        self.camera_m = camera_m
        self.offsets = [sweep_offsets(h) for h in range(4)]

    def grid_cell(self, position):
        d = (np.asarray(position) - self.start) / GRID_M
        return int(round(d[0])), int(round(d[1]))

    def add(self, depth, position, heading):
        yaw = heading * math.pi / 2
        forward = np.array([-math.sin(yaw), math.cos(yaw)])
        right = np.array([-math.cos(yaw), -math.sin(yaw)])
        cp, sp = math.cos(self.pitch), math.sin(self.pitch)
        # The camera's forward axis pitched by p: horizontal part cos p, vertical sin p; its up
        # axis: horizontal -sin p, vertical cos p.
        ahead = depth * (cp - self.ray_up * sp)
        up = self.camera_m + depth * (sp + self.ray_up * cp)
        side = depth * self.ray_right
        keep = (up > FLOOR_M) & (up < HEIGHT_M) & (np.hypot(ahead, side) < RANGE_M)
        xz = (np.asarray(position) - self.start)[None, :] + ahead[keep][:, None] * forward + side[keep][:, None] * right
        cells = np.floor(xz / (GRID_M / FINE)).astype(int) + HALF * FINE
        inside = np.all((cells >= 0) & (cells < self.occupied.shape[0]), axis=1)
        self.occupied[cells[inside, 0], cells[inside, 1]] = True

    def blocked(self):
        """blocked[h][i, j]: the move of heading h from grid cell (i - HALF, j - HALF) is closed."""
        n = 2 * HALF + 1
        out = []
        size = self.occupied.shape[0]
        padded = np.zeros((size + 2 * 16 * FINE, size + 2 * 16 * FINE), dtype=bool)
        pad = 16 * FINE
        padded[pad:pad + size, pad:pad + size] = self.occupied
        for h in range(4):
            b = np.zeros((n, n), dtype=bool)
            for i, j in self.offsets[h]:
                # Map cell (FINE * gi + i, FINE * gj + j) for every grid cell gi, gj; the grid
                # cell's point is the map cell corner at FINE * g (the start's grid is exact).
                b |= padded[pad + i: pad + i + FINE * (n - 1) + 1: FINE, pad + j: pad + j + FINE * (n - 1) + 1: FINE]
            for ci, cj, ch in self.collided:
                if ch == h and abs(ci) <= HALF and abs(cj) <= HALF:
                    b[ci + HALF, cj + HALF] = True
            out.append(b)
        return out

    def moves_to_goal(self, goal, success_m):
        """Moves from each grid cell to within success_m of the goal over the open moves (-1: none known)."""
        blocked = self.blocked()
        n = 2 * HALF + 1
        dist = np.full((n, n), -1, dtype=np.int32)
        g = (np.asarray(goal) - self.start) / GRID_M + HALF
        queue = deque()
        # The cells within success_m of the goal: a box of that radius around it holds them all.
        reach = int(math.ceil(success_m / GRID_M)) + 1
        for i in range(max(0, int(g[0]) - reach), min(n, int(g[0]) + reach + 2)):
            for j in range(max(0, int(g[1]) - reach), min(n, int(g[1]) + reach + 2)):
                if math.hypot(i - g[0], j - g[1]) * GRID_M <= success_m + 1e-6:
                    dist[i, j] = 0
                    queue.append((i, j))
        while queue:
            i, j = queue.popleft()
            for h, (dx, dz) in enumerate(STEPS):
                pi, pj = i - dx, j - dz  # a cell whose move of heading h arrives here
                if 0 <= pi < n and 0 <= pj < n and dist[pi, pj] < 0 and not blocked[h][pi, pj]:
                    dist[pi, pj] = dist[i, j] + 1
                    queue.append((pi, pj))
        return dist, blocked


class Planner:
    def __init__(self, args, success_m):
        self.args, self.success_m = args, success_m
        self.map = None

    def start(self):
        self.map = None

    def act(self, obs, first, info):
        position, heading = info["pose"][:2], int(info["pose"][2])
        if self.map is None:
            a = self.args
            self.map = DepthMap(position, a.pitch_deg, a.fov_deg, a.camera_m, obs["depth"].shape[1], obs["depth"].shape[0])
            self.last = None
        elif self.last is not None and info["collision"]:
            self.map.collided.add(self.last)
        self.map.add(obs["depth"], position, heading)
        dist, blocked = self.map.moves_to_goal(obs["goal"], self.success_m)
        i, j = self.map.grid_cell(position)
        best = None
        for turn in (0, 1, 3, 2):  # the way it faces first, then right, left, behind
            h = (heading + turn) % 4
            dx, dz = STEPS[h]
            ni, nj = i + dx + HALF, j + dz + HALF
            if not (0 <= ni < dist.shape[0] and 0 <= nj < dist.shape[1]) or blocked[h][i + HALF, j + HALF]:
                continue
            if dist[ni, nj] >= 0 and (best is None or dist[ni, nj] < best[0]):
                best = (dist[ni, nj], turn)
        self.last = None
        if best is None:
            return TURN_RIGHT
        turn = best[1]
        if turn == 0:
            self.last = (i, j, heading)
            return MOVE_AHEAD
        return TURN_LEFT if turn == 3 else TURN_RIGHT


def perception_check(env, planner_args, rooms, poses_per_room, seed):
    """The map's eyes: for random poses, the move ahead marked blocked against the simulator."""
    rng = np.random.default_rng(seed)
    counts = {"true_blocked": 0, "false_blocked": 0, "true_open": 0, "missed_blocked": 0}
    for scene in range(rooms):
        for _ in range(poses_per_room):
            obs, info = env.reset(seed=int(rng.integers(1 << 30)), options=dict(scene=scene, goals="any"))
            position, heading = info["pose"][:2], int(info["pose"][2])
            m = DepthMap(position, planner_args.pitch_deg, planner_args.fov_deg, planner_args.camera_m,
                         obs["depth"].shape[1], obs["depth"].shape[0])
            m.add(obs["depth"], position, heading)
            predicted = bool(m.blocked()[heading][HALF, HALF])
            _, _, _, _, step = env.step(MOVE_AHEAD)
            truth = bool(step["collision"])
            key = ("true_blocked" if truth else "false_blocked") if predicted else ("missed_blocked" if truth else "true_open")
            counts[key] += 1
    blocked = counts["true_blocked"] + counts["missed_blocked"]
    marked = counts["true_blocked"] + counts["false_blocked"]
    counts["recall"] = counts["true_blocked"] / blocked if blocked else None
    counts["precision"] = counts["true_blocked"] / marked if marked else None
    return counts


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--episodes-file", action="append", required=True, help="an episodes file (repeatable)")
    parser.add_argument("--out", default="runs/generalisation-map-planner")
    parser.add_argument("--pitch-deg", type=float, default=-45.0, help="sim.camera.pitch_deg")
    parser.add_argument("--fov-deg", type=float, default=90.0, help="sim.camera.fov_deg (vertical)")
    parser.add_argument("--camera-m", type=float, default=0.9, help="sim.camera.height_m")
    parser.add_argument("--perception-poses", type=int, default=200, help="poses per room for perception.json (0: none)")
    args = parser.parse_args()
    for path in args.episodes_file:
        if not os.path.isfile(path):
            parser.error(f"{path}: not found")
    import hernav

    camera = {"sim.camera.pitch_deg": args.pitch_deg, "sim.camera.fov_deg": args.fov_deg,
              "sim.camera.height_m": args.camera_m, "sim.camera.width": 64, "sim.camera.height": 64,
              "sim.grid_size": GRID_M, "sim.agent_radius": RADIUS_M, "sim.agent_height": HEIGHT_M,
              "sim.actions": "core", "sim.pose_cache": False}
    for path in args.episodes_file:
        data, scenes = read_episodes(path)
        if abs(data["drawn_with"]["grid_size"] - GRID_M) > 1e-9:
            sys.exit(f"map_planner: {path} was drawn on a {data['drawn_with']['grid_size']} m grid, not {GRID_M} m")
        name = os.path.splitext(os.path.basename(path))[0]
        out = os.path.join(args.out, name)
        os.makedirs(out, exist_ok=True)

        def env_for(fatal):
            return hernav.Env(overrides=dict(camera, **{"sim.scenes": scenes, "task.collision_ends_episode": fatal}),
                              depth=True)

        fatal_env, lenient_env = env_for(True), env_for(False)
        planner = Planner(args, fatal_env._task.success_distance)
        if args.perception_poses:
            counts = perception_check(fatal_env, args, len(scenes), args.perception_poses, seed=1)
            with open(os.path.join(out, "perception.json"), "w") as f:
                json.dump(counts, f, indent=1)
            print(f"map_planner: {name}: the move ahead marked blocked: recall {counts['recall']:.3f}, "
                  f"precision {counts['precision']:.3f}", file=sys.stderr)
        rows = play(fatal_env, planner.act, planner.start, data["episodes"], GRID_M)
        lenient = play(lenient_env, planner.act, planner.start, data["episodes"], GRID_M)
        for r, q in zip(rows, lenient):
            r.update(outcome_collisions_not_fatal=q["outcome"], steps_collisions_not_fatal=q["steps"],
                     spl_collisions_not_fatal=q["spl"])
        with open(os.path.join(out, "episodes.csv"), "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
        result = dict(summary(rows, lenient), episodes_file=os.path.abspath(path), settings=camera)
        with open(os.path.join(out, "result.json"), "w") as f:
            json.dump(result, f, indent=1)
        print(f"map_planner: {name}: success {result['success_rate']:.3f} (collisions not fatal "
              f"{result['collisions_not_fatal']['success_rate']:.3f}), collisions {result['collision_rate']:.3f}, "
              f"time-outs {result['timeout_rate']:.3f}, SPL {result['spl']:.3f}", file=sys.stderr)


if __name__ == "__main__":
    main()
