"""The generalisation study's map planner (experiments/generalisation/map_planner.py): its depth
back-projection puts a wall where the camera saw it, in every heading, and its search goes round
what is mapped. Checked on depth images worked out from the camera's geometry, not rendered."""
import importlib.util
import math
import os

import numpy as np

from conftest import SOURCE

SCRIPT = os.path.join(SOURCE, "experiments", "generalisation", "map_planner.py")
spec = importlib.util.spec_from_file_location("map_planner", SCRIPT)
planner = importlib.util.module_from_spec(spec)
spec.loader.exec_module(planner)

PITCH, FOV, CAMERA_M, SIZE = -45.0, 90.0, 0.9, 64


def wall_depth(distance_m):
    """The z-depth image of a flat floor with a wall across the view `distance_m` ahead of the camera."""
    tan = math.tan(math.radians(FOV) / 2)
    right = (2 * (np.arange(SIZE) + 0.5) / SIZE - 1) * tan
    up = (1 - 2 * (np.arange(SIZE) + 0.5) / SIZE) * tan
    _, up = np.meshgrid(right, up)
    p = math.radians(PITCH)
    horizontal, vertical = math.cos(p) - up * math.sin(p), math.sin(p) + up * math.cos(p)
    to_wall = np.where(horizontal > 0, distance_m / np.maximum(horizontal, 1e-9), np.inf)
    to_floor = np.where(vertical < 0, -CAMERA_M / np.minimum(vertical, -1e-9), np.inf)
    return np.minimum(to_wall, to_floor).astype(np.float32)


def test_a_wall_close_ahead_closes_the_move_ahead_and_only_that_in_every_heading():
    for heading in range(4):
        m = planner.DepthMap((1.0, 2.0), PITCH, FOV, CAMERA_M, SIZE, SIZE)
        m.add(wall_depth(0.25), (1.0, 2.0), heading)
        blocked = m.blocked()
        centre = planner.HALF
        assert blocked[heading][centre, centre], f"heading {heading}: a wall 0.25 m ahead is within a move"
        assert not blocked[(heading + 2) % 4][centre, centre], f"heading {heading}: nothing behind"
        # The wall lies along the heading's direction: marked cells are 0.25 m ahead of the start.
        cells = np.argwhere(m.occupied)
        xz = (cells - planner.HALF * planner.FINE + 0.5) * (planner.GRID_M / planner.FINE)
        dx, dz = planner.STEPS[heading]
        ahead = xz @ np.array([dx, dz], dtype=float)
        assert len(cells) > 0 and np.all(np.abs(ahead - 0.25) < 0.05), f"heading {heading}"


def test_a_wall_farther_than_a_move_leaves_it_open():
    m = planner.DepthMap((0.0, 0.0), PITCH, FOV, CAMERA_M, SIZE, SIZE)
    m.add(wall_depth(0.6), (0.0, 0.0), 0)
    assert not m.blocked()[0][planner.HALF, planner.HALF]
    assert m.occupied.any(), "the wall is mapped"


def test_the_search_counts_moves_to_the_radius_and_goes_round_the_map():
    # Open floor: the goal five cells along +z, the radius two cells: three moves.
    m = planner.DepthMap((0.0, 0.0), PITCH, FOV, CAMERA_M, SIZE, SIZE)
    goal = (0.0, 5 * planner.GRID_M)
    dist, _ = m.moves_to_goal(goal, 2 * planner.GRID_M)
    assert dist[planner.HALF, planner.HALF] == 3
    # A wall across the way, seven cells wide, between the start and the goal: a longer way round.
    z = int(round(2.5 * planner.FINE)) + planner.HALF * planner.FINE
    m.occupied[(planner.HALF - 3) * planner.FINE:(planner.HALF + 4) * planner.FINE, z] = True
    dist, _ = m.moves_to_goal(goal, 2 * planner.GRID_M)
    assert dist[planner.HALF, planner.HALF] > 3 + 2 * 3
    # Closed in on every side: no way is known.
    m.occupied[:, :] = False
    m.collided.update({(0, 0, h) for h in range(4)})
    dist, _ = m.moves_to_goal(goal, 2 * planner.GRID_M)
    assert dist[planner.HALF, planner.HALF] == -1
