"""The learning comparison's analysis scripts (experiments/sb3-comparison/compare_report.py and
tune_hernav.py): the numbers that study's README reports come from these functions, so they are
checked on curves whose answers are worked out by hand. Marked sb3: they run with the comparison's
environment (make test-sb3)."""
import importlib.util
import json
import os
import subprocess
import sys

import pytest

from conftest import SOURCE

pytestmark = pytest.mark.sb3

SCRIPTS = os.path.join(SOURCE, "experiments", "sb3-comparison")


def load(name):
    spec = importlib.util.spec_from_file_location(name, os.path.join(SCRIPTS, f"{name}.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


compare_report = load("compare_report")
tune_hernav = load("tune_hernav")


def curve(successes, seconds_apart=10.0, steps_apart=1000):
    return [{"wall_s": seconds_apart * (i + 1), "env_steps": steps_apart * (i + 1), "success": s}
            for i, s in enumerate(successes)]


def test_first_time_by_one_evaluation_and_by_a_held_mean():
    # One evaluation first reads 0.97 at the second; the mean of three in a row first does at the
    # sixth: (0.97 + 0.97 + 0.98) / 3 = 0.973 (the fourth and fifth give 0.950 and 0.947).
    c = curve([0.90, 0.98, 0.90, 0.97, 0.97, 0.98])
    assert compare_report.first_time(c, 0.97) == (20.0, 2000)
    assert compare_report.first_time(c, 0.97, window=3) == (60.0, 6000)
    assert compare_report.first_time(c, 0.99) is None


def test_final_is_the_mean_of_the_last_three_evaluations():
    assert compare_report.final(curve([0.1, 0.9, 0.8, 0.7])) == pytest.approx(0.8)
    assert compare_report.final(curve([0.6])) == pytest.approx(0.6)


def test_wilson_interval_holds_the_rate_and_narrows_with_more_episodes():
    low, high = compare_report.wilson(50, 100)
    assert low == pytest.approx(1 - high) and 0.40 < low < 0.41  # symmetric at one half: 0.404-0.596
    low_k, high_k = compare_report.wilson(980, 1000)
    low_6k, high_6k = compare_report.wilson(5880, 6000)
    assert low_k < 0.98 < high_k and low_6k < 0.98 < high_6k
    assert high_6k - low_6k < 0.5 * (high_k - low_k)  # about 1 / sqrt(6) as wide
    assert compare_report.wilson(100, 100)[1] == pytest.approx(1.0)  # never above 1


def results_file(path, runs):
    with open(path, "w") as f:
        json.dump({"runs": {f"{r['name']}/{r['seed']}": r for r in runs}}, f)
    return str(path)


def run_of(name, seed, successes, seconds_apart):
    return {"name": name, "seed": seed, "curve": curve(successes, seconds_apart)}


def test_read_runs_pools_files_and_refuses_a_seed_twice(tmp_path):
    a = results_file(tmp_path / "a.json", [run_of("hernav", 1, [0.5], 1)])
    b = results_file(tmp_path / "b.json", [run_of("hernav", 2, [0.5], 1)])
    assert sorted(r["seed"] for r in compare_report.read_runs([a, b])) == [1, 2]
    with pytest.raises(SystemExit, match="hernav seed 1 is in both .*a.json and .*a.json"):
        compare_report.read_runs([a, a])
    (tmp_path / "bad.json").write_text("{}")
    with pytest.raises(SystemExit, match="bad.json: not a compare_sb3.py results file"):
        compare_report.read_runs([str(tmp_path / "bad.json")])


def test_report_times_hernav_against_the_best_peer_per_seed(tmp_path):
    # The peer ends at 0.97 on both seeds (its last three evaluations), the level timed. hernav
    # evaluated every 2 s first reads 0.97 at 4 s and 6 s; the peer, every 10 s, at 40 s and 30 s:
    # 10x and 5x sooner, median 7.5x.
    runs = [run_of("hernav", 1, [0.5, 0.97, 0.99, 0.99, 0.99], 2),
            run_of("hernav", 2, [0.5, 0.9, 0.98, 0.99, 0.99], 2),
            run_of("dqn_her", 1, [0.5, 0.9, 0.9, 0.97, 0.97, 0.97], 10),
            run_of("dqn_her", 2, [0.5, 0.9, 0.97, 0.96, 0.98, 0.97], 10)]
    out = subprocess.run([sys.executable, os.path.join(SCRIPTS, "compare_report.py"),
                          results_file(tmp_path / "r.json", runs)], capture_output=True, text=True, check=True).stdout
    assert "time to 0.970 greedy success (the best peer's final):" in out
    assert "- seed 1: hernav 4 s / 2,000 steps; SB3 DQN + HER 40 s / 4,000 steps, 10.0x sooner, 2.0x fewer steps" in out
    assert "- seed 2: hernav 6 s / 3,000 steps; SB3 DQN + HER 30 s / 3,000 steps, 5.0x sooner, 1.0x fewer steps" in out
    assert "- median over 2 seeds: 7.5x sooner" in out


def test_tune_hernav_reads_the_trainers_evaluation_line_and_holds():
    line = ("train: episode 1550: greedy success 0.97, collisions 0.01, SPL 0.83, "
            "after 201.934 s of training (evaluations left out)")
    m = tune_hernav.EVALUATION_LINE.search(line)
    assert m and (int(m.group(1)), float(m.group(2)), float(m.group(3))) == (1550, 0.97, 201.934)
    c = [{"success": s} for s in (0.9, 0.96, 0.99)]
    assert tune_hernav.held(c[:2], 3) == 0.0  # fewer evaluations than the window
    assert tune_hernav.held(c, 3) == pytest.approx(0.95)
    assert tune_hernav.parse_variant("n3=rl.update.n_step=3,rl.her.k=8") == ("n3", ["rl.update.n_step=3", "rl.her.k=8"])
    with pytest.raises(SystemExit, match="has no name"):
        tune_hernav.parse_variant("=rl.her.k=8")
