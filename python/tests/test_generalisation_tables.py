"""experiments/generalisation/tables.py's own arithmetic for the peer rows (the room bootstrap and
the paired difference), on synthetic outcomes whose answers are known."""
import importlib.util
import os
import random

import pytest

from conftest import SOURCE

spec = importlib.util.spec_from_file_location(
    "tables", os.path.join(SOURCE, "experiments", "generalisation", "tables.py"))
tables = importlib.util.module_from_spec(spec)
spec.loader.exec_module(tables)


def rows(rates, per_room=5, seed=0):
    """Episodes of rooms whose success rates are `rates`, numbered as an episodes file numbers them."""
    rng = random.Random(seed)
    out = []
    for room, rate in enumerate(rates):
        for _ in range(per_room):
            out.append({"episode": str(len(out)), "scene": str(room),
                        "outcome": "success" if rng.random() < rate else "collision"})
    return out


def test_the_room_bootstrap_covers_the_true_rate_and_widens_with_rooms_that_differ():
    success = lambda r: r["outcome"] == "success"  # noqa: E731
    covered = 0
    for seed in range(20):
        mean, low, high = tables.room_bootstrap(tables.by_room(rows([0.8] * 200, seed=seed), success), draws=400)
        covered += low <= 0.8 <= high
        assert low <= mean <= high
    assert covered >= 16, "a 95 % interval holds the true rate in most of 20 studies"
    # The same mean rate, once as rooms alike and once as rooms all-or-nothing: clustering widens it.
    alike = tables.room_bootstrap(tables.by_room(rows([0.5] * 100, per_room=10), success))
    split = tables.room_bootstrap(tables.by_room(rows([1.0, 0.0] * 50, per_room=10), success))
    assert split[2] - split[1] > 2 * (alike[2] - alike[1])


def test_the_paired_difference_is_zero_against_itself_and_refuses_other_episodes():
    played = rows([0.7] * 50)
    assert tables.paired(played, played) == (0.0, 0.0, 0.0)
    better = [dict(r, outcome="success") for r in played]
    mean, low, high = tables.paired(better, played)
    assert mean == pytest.approx(sum(r["outcome"] != "success" for r in played) / len(played))
    assert 0 < low <= mean <= high
    with pytest.raises(SystemExit, match="same episodes"):
        tables.paired(played[:-1], played)


def test_the_two_level_bootstrap_widens_when_seeds_disagree():
    # 100 rooms, 3 seeds, 5 episodes each: seeds that agree, then seeds of 0.6 / 0.8 / 1.0 success.
    agree = {room: {seed: [1] * 4 + [0] for seed in (1, 2, 3)} for room in range(100)}
    spread = {room: {1: [1] * 3 + [0] * 2, 2: [1] * 4 + [0], 3: [1] * 5} for room in range(100)}
    mean, low, high = tables.two_level_bootstrap(agree, draws=500)
    assert (mean, low, high) == (0.8, 0.8, 0.8), "every resample sees the same rooms and seeds"
    mean, low, high = tables.two_level_bootstrap(spread, draws=500)
    assert mean == pytest.approx(0.8) and low < 0.7 and high > 0.9
