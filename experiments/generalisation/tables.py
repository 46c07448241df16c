#!/usr/bin/env python3
"""The study README's tables, from the experiments' own results files: the screen's
(results.json, from config.yaml) and the final experiment's (final/results.json, from final.yaml).
Prints them; with --write, puts them between the README's markers instead.
Usage: python3 experiments/generalisation/tables.py [--write]"""
import csv
import json
import os
import random
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def load(path):
    with open(path) as f:
        return json.load(f)


def pct_ci(cell, key="success"):
    low, high = cell[key + "_ci95"]
    return f"{100 * cell[key]:.1f} % [{100 * low:.1f}, {100 * high:.1f}]"


def pct(x):
    return f"{100 * x:.1f} %"


def cells(results, episode_set):
    return {c["name"]: c for c in results.get("episode_sets", []) if c["set"] == episode_set}


def cost(results, name):
    """Frames (training steps) and CPU-hours (one thread per run) of a configuration's runs."""
    config = next(c for c in results["configs"] if c["name"] == name)
    runs = config["runs"]
    frames = sum(r["train_steps"] for r in runs) / len(runs)
    hours = sum(r["seconds"] for r in runs) / len(runs) / 3600
    return f"{frames / 1e6:.2f} M", f"{hours:.2f}"


# Each peer run (peer/<folder>), its label, and the final agent whose inputs it learned from.
# Each peer's folder in peer/, its label, and the episodes of the final agent whose inputs it has.
PEERS = [("dqn_her-s1", "SB3 DQN + HER (peer)", "final/episodes/final"),
         ("recurrent_ppo-s1", "SB3 RecurrentPPO (peer)", "final/episodes/final"),
         ("recurrent_ppo-second-s1", "SB3 RecurrentPPO (peer, the second final agent's inputs)",
          "final-second/episodes/final-second"),
         ("recurrent_ppo-way-s1", "SB3 RecurrentPPO (peer, the third final agent's inputs, the way too)",
          "map-way/episodes/final-way")]


def read_episodes(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def by_room(rows, value):
    rooms = {}
    for r in rows:
        rooms.setdefault(r["scene"], []).append(value(r))
    return [rooms[k] for k in sorted(rooms, key=int)]


def room_bootstrap(groups, draws=2000, seed=1):
    """The mean over episodes and its 95 % interval, resampling rooms (one seed: the two-level
    bootstrap's first level). groups: each room's values."""
    return two_level_bootstrap({room: {1: values} for room, values in enumerate(groups)}, draws, seed)


def paired_cells(runs, references):
    """{room: {seed: [success minus the reference's]}}, episode by episode: runs and references
    are {seed: episodes.csv rows}, seed k against seed k."""
    cells = {}
    for seed, rows in runs.items():
        reference = {r["episode"]: r for r in references[seed]}
        if set(reference) != {r["episode"] for r in rows}:
            sys.exit("tables.py: the rows and their reference did not play the same episodes")
        for r in rows:
            o = reference[r["episode"]]
            if any(o[k] != r[k] for k in ("scene", "start_cell", "goal_cell") if k in o and k in r):
                sys.exit("tables.py: the rows and their reference did not play the same episodes")
            cells.setdefault(r["scene"], {}).setdefault(seed, []).append((r["outcome"] == "success") -
                                                                        (o["outcome"] == "success"))
    return cells


def paired(rows, reference):
    """The paired difference in success (rows minus reference, episode by episode) and its interval."""
    cells = paired_cells({1: rows}, {1: reference})
    return room_bootstrap([cells[room][1] for room in sorted(cells, key=int)])


def share(rows, outcome, key="outcome"):
    """The share of episodes whose `key` column is `outcome`."""
    return sum(r[key] == outcome for r in rows) / len(rows)


def success_cells(runs, key="outcome"):
    """{room: {seed: [succeeded]}} of runs ({seed: episodes.csv rows}), for two_level_bootstrap."""
    out = {}
    for seed, rows in runs.items():
        for r in rows:
            out.setdefault(r["scene"], {}).setdefault(seed, []).append(r[key] == "success")
    return out


def episode_stats(rows):
    """One run's episodes.csv rows as a table's cells: success under both collision rules (rooms
    resampled), SPL, collision and time-out shares."""
    success = lambda key: lambda r: r[key] == "success"  # noqa: E731
    return {"success": room_bootstrap(by_room(rows, success("outcome"))),
            "success_not_fatal": room_bootstrap(by_room(rows, success("outcome_collisions_not_fatal"))),
            "spl": sum(float(r["spl"]) for r in rows) / len(rows),
            "collisions": share(rows, "collision"), "timeouts": share(rows, "timeout")}


def peer_cells():
    """Each peer run's validation cell, from its result.json and episodes.csv (peer/)."""
    out = []
    for folder, label, agent in PEERS:
        path = os.path.join(HERE, "peer", folder)
        if not os.path.isfile(os.path.join(path, "result.json")):
            continue
        result, rows = load(os.path.join(path, "result.json")), read_episodes(os.path.join(path, "episodes.csv"))
        agent_rows = os.path.join(HERE, f"{agent}-validation-rooms.csv")
        out.append({"label": label, "result": result, "rows": rows, "agent_rows": agent_rows, **episode_stats(rows)})
    return out


def interval(triple, signed=False):
    mean, low, high = (100 * x for x in triple)
    return f"{mean:+.1f} [{low:+.1f}, {high:+.1f}]" if signed else f"{mean:.1f} % [{low:.1f}, {high:.1f}]"


def peer_rows():
    baseline = read_episodes(os.path.join(HERE, "final", "episodes", "baseline-validation-rooms.csv"))
    out = []
    for c in peer_cells():
        r = c["result"]
        out.append(f"| {c['label']} | 1 | {interval(c['success'])} | {interval(c['success_not_fatal'])} | "
                   f"{c['spl']:.2f} | {pct(c['collisions'])} | {pct(c['timeouts'])} | – | "
                   f"{interval(paired(c['rows'], baseline), True)} | {r['train_steps'] / 1e6:.2f} M | "
                   f"{r['cpu_seconds'] / 3600:.2f} |")
    return out


def two_level_bootstrap(cells, draws=2000, seed=1):
    """cells: {room: {seed: [values]}}. The mean and its 95 % interval, resampling rooms, then
    seeds (one draw of seeds for all rooms of a resample), as the experiments' reports do."""
    rng = random.Random(seed)
    rooms = sorted(cells)
    seeds = sorted({k for r in rooms for k in cells[r]})
    mean = sum(sum(v) for r in rooms for v in cells[r].values()) / sum(len(v) for r in rooms for v in cells[r].values())
    means = []
    for _ in range(draws):
        picked_rooms = [rooms[rng.randrange(len(rooms))] for _ in rooms]
        picked_seeds = [seeds[rng.randrange(len(seeds))] for _ in seeds] if len(seeds) > 1 else seeds
        values = [x for r in picked_rooms for k in picked_seeds for x in cells[r].get(k, [])]
        means.append(sum(values) / len(values))
    means.sort()
    return mean, means[int(0.025 * draws)], means[int(0.975 * draws) - 1]


def stop_table():
    """compass-depth with a STOP action against compass-depth (the oracle stop), seed k against
    seed k, episode by episode (screen-episodes/, copied from the screen's runs)."""
    folder = os.path.join(HERE, "screen-episodes")
    def seeds(name):
        return {k: read_episodes(os.path.join(folder, f"{name}-seed-{k}-validation-rooms.csv")) for k in (1, 2, 3)}

    runs, oracle = seeds("compass-depth-stop"), seeds("compass-depth")
    cells = paired_cells(runs, oracle)
    outcomes = {}
    for r in (r for rows in runs.values() for r in rows):
        outcomes[r["outcome"]] = outcomes.get(r["outcome"], 0) + 1
    n = sum(outcomes.values())
    shares = ", ".join(f"{k} {pct(v / n)}" for k, v in sorted(outcomes.items()))
    return ("| comparison | seeds | episodes | Δ success (a collision fails) | STOP run's outcomes |\n|---|---|---|---|---|\n"
            f"| compass-depth-stop − compass-depth | 3 | {n} | {interval(two_level_bootstrap(cells), True)} | {shares} |")


def peer_table():
    """The peers against the final agent whose inputs they learned from, on the same 500 validation
    episodes (paired)."""
    out = ["| peer | training steps | CPU-hours | success (a collision fails) | Δ success to that final agent | "
           "during training: success on the first 100 episodes, at 1/7 … 6/7 of the budget |", "|---|---|---|---|---|---|"]
    for c in peer_cells():
        r = c["result"]
        curve = ", ".join(f"{100 * p['success_100']:.0f} %" for p in r["curve"])
        out.append(f"| {c['label']} | {r['train_steps']:,} | {r['cpu_seconds'] / 3600:.2f} | {interval(c['success'])} | "
                   f"{interval(paired(c['rows'], read_episodes(c['agent_rows'])), True)} | {curve} |")
    return "\n".join(out)


def final_seeds_row(final, confirm):
    """The final agent over seeds 1-3: seed 1 from final.yaml, seeds 2 and 3 from confirm.yaml,
    pooled from their episodes files with the two-level bootstrap (hernav experiment's report
    covers one experiment file's runs)."""
    def episodes(set_name):
        files = {1: os.path.join(HERE, "final", "episodes", f"final-{set_name}.csv")}
        files.update({k: os.path.join(HERE, "confirm", "episodes", f"final-seed-{k}-{set_name}.csv") for k in (2, 3)})
        return {k: read_episodes(f) for k, f in files.items()}

    runs, bundled = episodes("validation-rooms"), episodes("bundled-rooms")
    # Δ to the baseline, seed k against seed k (the screen's baseline runs, screen-episodes/).
    baseline = {k: read_episodes(os.path.join(HERE, "screen-episodes", f"baseline-seed-{k}-validation-rooms.csv"))
                for k in runs}
    delta = paired_cells(runs, baseline)
    rows = [r for v in runs.values() for r in v]
    bundled_rows = [r for v in bundled.values() for r in v]
    trained = [r for c in final["configs"] if c["name"] == "final" for r in c["runs"]] + \
              [r for c in confirm["configs"] for r in c["runs"]]
    frames = sum(r["train_steps"] for r in trained) / len(trained) / 1e6
    hours = sum(r["seconds"] for r in trained) / len(trained) / 3600
    return (f"| **final** (300 rooms), seeds 1–3 | {len(runs)} | "
            f"{interval(two_level_bootstrap(success_cells(runs)))} | "
            f"{interval(two_level_bootstrap(success_cells(runs, 'outcome_collisions_not_fatal')))} | "
            f"{sum(float(r['spl']) for r in rows) / len(rows):.2f} | {pct(share(rows, 'collision'))} | "
            f"{pct(share(rows, 'timeout'))} | {pct(share(bundled_rows, 'success'))} | "
            f"{interval(two_level_bootstrap(delta), True)} | {frames:.2f} M | {hours:.2f} |")


def validation_table(screen, final, confirm=None):
    rows = [("baseline", screen), ("compass", screen), ("depth", screen), ("compass-depth", screen),
            ("collision-ends-5", screen), ("collision-ends-1", screen), ("collision-ends-10", screen),
            ("collision-costs-5", screen), ("epsilon-half", screen), ("geodesic", screen), ("full", screen),
            ("full-depth", screen), ("full-minus-compass", screen), ("full-minus-collision-rule", screen),
            ("full-minus-epsilon", screen), ("blind", screen), ("oracle", screen)]
    if final:
        rows.insert(4, ("final", final))
    rows.insert(4, ("compass-depth-stop", screen))
    out = ["| configuration | seeds | success (a collision fails) | success (collisions not fatal) | SPL | "
           "collisions | time-outs | bundled rooms: success | Δ success to baseline | frames | CPU-hours |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, results in rows:
        v = cells(results, "validation-rooms").get(name)
        if v is None:
            continue
        b = cells(results, "bundled-rooms").get(name)
        delta = "–"
        if "success_difference" in v and v.get("difference_to", "").startswith("baseline"):
            low, high = v["success_difference_ci95"]
            delta = f"{100 * v['success_difference']:+.1f} [{100 * low:+.1f}, {100 * high:+.1f}]"
        frames, hours = cost(results, name)
        label = f"**{name}** (300 rooms)" if results is final else name
        out.append(f"| {label} | {len(v['seeds'])} | {pct_ci(v)} | {pct_ci(v, 'success_collisions_not_fatal')} | "
                   f"{v['spl']:.2f} | {pct(v['collision_rate'])} | {pct(v['timeout_rate'])} | "
                   f"{pct(b['success']) if b else '–'} | {delta} | {frames} | {hours} |")
        if results is final:
            if confirm:
                out.append(final_seeds_row(final, confirm))
            out.extend(peer_rows())
    return "\n".join(out)


def test_table(final):
    out = ["| agent | set | episodes | success (a collision fails) | success (collisions not fatal) | SPL | "
           "collisions | time-outs |", "|---|---|---|---|---|---|---|---|"]
    for c in final.get("episode_sets", []):
        if not c["final"]:
            continue
        out.append(f"| {c['name']} | {c['set']} | {c['episodes']} | {pct_ci(c)} | "
                   f"{pct_ci(c, 'success_collisions_not_fatal')} | {c['spl']:.2f} | {pct(c['collision_rate'])} | "
                   f"{pct(c['timeout_rate'])} |")
    return "\n".join(out)


NEAR_FIELD = [("near-field", "compass-depth"), ("near-field", "down-30"), ("near-field", "down-45"),
              ("near-field", "down-30-strip-8x8"), ("collision-depth", "ends-5"), ("collision-depth", "costs-5"),
              ("collision-depth", "down-30-ends-5"), ("collision-depth-45", "down-45-ends-5")]


def near_field_table(final):
    """The screens after the first test (near-field.yaml, collision-depth.yaml,
    collision-depth-45.yaml): each row on the validation, development (the first test's nine
    hand-made rooms) and bundled rooms, with its paired difference to compass-depth on the first
    two, episode by episode (each study's episodes/); the first final agent on the same development
    episodes (they are the first test's hand-made file) for reference."""
    out = ["| configuration | seeds | validation: success | Δ to compass-depth | development rooms: success | "
           "Δ to compass-depth | development: collisions, time-outs | development: SPL | bundled rooms: success | "
           "CPU-hours |", "|---|---|---|---|---|---|---|---|---|---|"]

    def episodes(study, name, episode_set):
        return read_episodes(os.path.join(HERE, study, "episodes", f"{name}-{episode_set}.csv"))

    for study, name in NEAR_FIELD:
        path = os.path.join(HERE, study, "results.json")
        if not os.path.isfile(path):
            continue
        results = load(path)
        v, d = cells(results, "validation-rooms").get(name), cells(results, "development-rooms").get(name)
        if v is None or d is None:
            continue
        b = cells(results, "bundled-rooms").get(name)
        deltas = ["–", "–"]
        if name != "compass-depth":
            deltas = [interval(paired(episodes(study, name, s), episodes("near-field", "compass-depth", s)), True)
                      for s in ("validation-rooms", "development-rooms")]
        out.append(f"| {name} | {len(v['seeds'])} | {pct_ci(v)} | {deltas[0]} | {pct_ci(d)} | {deltas[1]} | "
                   f"{pct(d['collision_rate'])}, {pct(d['timeout_rate'])} | {d['spl']:.2f} | "
                   f"{pct(b['success']) if b else '–'} | {cost(results, name)[1]} |")
    if final:
        h = cells(final, "hand-made")["final"]
        out.append(f"| first final agent (300 rooms, final.yaml) | 1 | – | – | {pct_ci(h)} | – | "
                   f"{pct(h['collision_rate'])}, {pct(h['timeout_rate'])} | {h['spl']:.2f} | – | – |")
    return "\n".join(out)


def episodes_row(label, set_name, rows):
    """A test-table row computed from an episodes.csv (an agent evaluated with hernav eval
    --episodes-file rather than inside the experiment): rooms-bootstrap intervals."""
    c = episode_stats(rows)
    return (f"| {label} | {set_name} | {len(rows)} | {interval(c['success'])} | {interval(c['success_not_fatal'])} | "
            f"{c['spl']:.2f} | {pct(c['collisions'])} | {pct(c['timeouts'])} |")


def second_test_table(second):
    """The second sealed test (final-second.yaml, opened once): every row of the experiment, then
    the first final agent (final.yaml's, evaluated from models/general before the second replaced
    it) on the same files, from its episodes.csv."""
    table = test_table(second)
    folder = os.path.join(HERE, "final-second", "episodes")
    for set_file, set_name in (("test-rooms", "test"), ("hand-made-rooms", "hand-made")):
        path = os.path.join(folder, f"first-final-{set_file}.csv")
        if os.path.isfile(path):
            table += "\n" + episodes_row("first final agent (final.yaml)", set_name, read_episodes(path))
    return table


def second_against_first():
    """The second final agent against the first, episode by episode on every set both played (the
    development file is the first test's hand-made file)."""
    first = os.path.join(HERE, "final", "episodes")
    second = os.path.join(HERE, "final-second", "episodes")
    sets = [("validation rooms", os.path.join(first, "final-validation-rooms.csv"), "validation-rooms"),
            ("development rooms (the first test's hand-made)", os.path.join(first, "final-hand-made-rooms.csv"),
             "development-rooms"),
            ("second test: generated", os.path.join(second, "first-final-test-rooms.csv"), "test-rooms"),
            ("second test: hand-made", os.path.join(second, "first-final-hand-made-rooms.csv"), "hand-made-rooms")]
    out = ["| set | episodes | first final agent | second final agent | Δ success (second − first) |", "|---|---|---|---|---|"]
    for label, first_file, set_file in sets:
        a, b = read_episodes(first_file), read_episodes(os.path.join(second, f"final-second-{set_file}.csv"))
        out.append(f"| {label} | {len(b)} | {pct(share(a, 'success'))} | {pct(share(b, 'success'))} | "
                   f"{interval(paired(b, a), True)} |")
    return "\n".join(out)


def third_test_table(third):
    """The third sealed test (final-third.yaml, opened once): every row of the experiment, then the
    RecurrentPPO peer on the second final agent's inputs (trained after the second test, played with
    peer_sb3.py --trained --play) on the same files, from its episodes.csv."""
    table = test_table(third)
    peers = [("recurrent_ppo-second-s1", "peer: RecurrentPPO (the second final agent's inputs)"),
             ("recurrent_ppo-way-s1", "peer: RecurrentPPO (the third's inputs; trained and played after the opening)")]
    for folder, label in peers:
        for set_file, set_name in (("third-test-rooms", "test"), ("third-hand-made-rooms", "hand-made")):
            path = os.path.join(HERE, "peer", folder, f"episodes-{set_file}.csv")
            if os.path.isfile(path):
                table += "\n" + episodes_row(label, set_name, read_episodes(path))
    return table


def third_against_second():
    """The third final agent (the map's way) against the second, episode by episode on every set of
    the third test's run folder."""
    folder = os.path.join(HERE, "final-third", "episodes")
    sets = [("validation rooms", "validation-rooms"), ("development rooms (rooms/)", "development-rooms"),
            ("third test: generated", "test-rooms"), ("third test: hand-made (rooms-third/)", "hand-made-rooms")]
    out = ["| set | episodes | second final agent | third final agent | Δ success (third − second) | "
           "time-outs second, third | collisions second, third |", "|---|---|---|---|---|---|---|"]
    for label, set_file in sets:
        a = read_episodes(os.path.join(folder, f"final-second-{set_file}.csv"))
        b = read_episodes(os.path.join(folder, f"final-way-{set_file}.csv"))
        out.append(f"| {label} | {len(b)} | {pct(share(a, 'success'))} | {pct(share(b, 'success'))} | "
                   f"{interval(paired(b, a), True)} | {pct(share(a, 'timeout'))}, {pct(share(b, 'timeout'))} | "
                   f"{pct(share(a, 'collision'))}, {pct(share(b, 'collision'))} |")
    return "\n".join(out)


def seed_runs(files):
    """{seed: episodes.csv rows} of the files ({seed: path}) that exist."""
    return {k: read_episodes(f) for k, f in files.items() if os.path.isfile(f)}


def second_seeds_table():
    """The second final agent over seeds 1-5 on the validation and development rooms: seed 1 from
    final-second.yaml, seeds 2 and 3 from confirm-second.yaml, 4 and 5 from
    confirm-second-more.yaml, pooled with the two-level bootstrap; on validation, seeds 1-3 paired
    seed by seed to the first final agent's seeds 1-3 (final/, confirm/)."""
    def runs(set_name):
        files = {1: os.path.join(HERE, "final-second", "episodes", f"final-second-{set_name}.csv")}
        files.update({k: os.path.join(HERE, "confirm-second", "episodes", f"final-second-seed-{k}-{set_name}.csv")
                      for k in (2, 3)})
        files.update({k: os.path.join(HERE, "confirm-second-more", "episodes", f"final-second-seed-{k}-{set_name}.csv")
                      for k in (4, 5)})
        return seed_runs(files)

    first = {1: read_episodes(os.path.join(HERE, "final", "episodes", "final-validation-rooms.csv"))}
    first.update({k: read_episodes(os.path.join(HERE, "confirm", "episodes", f"final-seed-{k}-validation-rooms.csv"))
                  for k in (2, 3)})
    out = ["| set | seeds | success by seed | pooled success | Δ to the first final agent, seed k against seed k "
           "(seeds 1–3) |",
           "|---|---|---|---|---|"]
    for label, set_name in (("validation rooms", "validation-rooms"), ("development rooms", "development-rooms")):
        by_seed = runs(set_name)
        rates = ", ".join(pct(share(rows, "success")) for rows in by_seed.values())
        delta = "–"
        if set_name == "validation-rooms":
            delta = interval(two_level_bootstrap(paired_cells({k: by_seed[k] for k in first}, first)), True)
        out.append(f"| {label} | {len(by_seed)} | {rates} | {interval(two_level_bootstrap(success_cells(by_seed)))} | {delta} |")
    return "\n".join(out)


LEVER_SETS = [("validation", "validation-rooms"), ("development (rooms/)", "development-rooms"),
              ("rooms-second/ (opened)", "second-hand-made-rooms")]


def lever_references(down_45_second):
    """Each lever row's reference, per set: the same agent without the lever, episode by episode.
    The second test's hand-made file was played by final-second.yaml itself (its hand-made-rooms
    set) and by hernav eval for down-45 (`down_45_second`)."""
    near, second = os.path.join(HERE, "near-field", "episodes"), os.path.join(HERE, "final-second", "episodes")
    return {"down-45": {"validation-rooms": os.path.join(near, "down-45-validation-rooms.csv"),
                        "development-rooms": os.path.join(near, "down-45-development-rooms.csv"),
                        "second-hand-made-rooms": down_45_second},
            "final-second": {"validation-rooms": os.path.join(second, "final-second-validation-rooms.csv"),
                             "development-rooms": os.path.join(second, "final-second-development-rooms.csv"),
                             "second-hand-made-rooms": os.path.join(second, "final-second-hand-made-rooms.csv")}}


def lever_table(folder, pairs, lever):
    """Each agent with a lever against the same agent without it, episode by episode, on the
    validation rooms, the development rooms (rooms/) and the second test's ten hand-made rooms
    (opened: a development set now; played with hernav eval --episodes-file). `pairs`: (the run
    with the lever, its label, the reference's key in lever_references)."""
    references = lever_references(os.path.join(HERE, "visit-memory", "episodes", "down-45-second-hand-made-rooms.csv"))
    out = [f"| agent | set | episodes | without {lever} | with it | Δ success (with − without) | "
           "time-outs without, with | collisions without, with |", "|---|---|---|---|---|---|---|---|"]
    for name, label, reference in pairs:
        for set_label, set_file in LEVER_SETS:
            mine, theirs = os.path.join(folder, f"{name}-{set_file}.csv"), references[reference][set_file]
            if not (os.path.isfile(mine) and os.path.isfile(theirs)):
                continue
            a, b = read_episodes(theirs), read_episodes(mine)
            out.append(f"| {name} against {label} | {set_label} | {len(b)} | {pct(share(a, 'success'))} | "
                       f"{pct(share(b, 'success'))} | {interval(paired(b, a), True)} | "
                       f"{pct(share(a, 'timeout'))}, {pct(share(b, 'timeout'))} | "
                       f"{pct(share(a, 'collision'))}, {pct(share(b, 'collision'))} |")
    return "\n".join(out)


def visit_memory_table():
    """visit-memory.yaml: the visit memory on down-45 (100 rooms) and the second final agent."""
    return lever_table(os.path.join(HERE, "visit-memory", "episodes"),
                       [("down-45-visits", "down-45 (100 rooms)", "down-45"),
                        ("final-visits", "the second final agent (300 rooms)", "final-second")], "the memory")


def map_way_table():
    """map-way.yaml: the map's way on down-45 (100 rooms) and the second final agent."""
    return lever_table(os.path.join(HERE, "map-way", "episodes"),
                       [("down-45-way", "down-45 (100 rooms)", "down-45"),
                        ("final-way", "the second final agent (300 rooms)", "final-second")], "the way")


def paired_seeds_row(label, without, with_lever):
    """A row of the seed tables: both agents' success by seed, pooled (two-level bootstrap), and the
    paired difference seed k against seed k, over the seeds both have; None with fewer than two."""
    seeds = sorted(set(without) & set(with_lever))
    if len(seeds) < 2:
        return None
    a, b = {k: without[k] for k in seeds}, {k: with_lever[k] for k in seeds}
    by_seed = lambda runs: ", ".join(pct(share(runs[k], "success")) for k in seeds)  # noqa: E731
    return (f"| {label} | {len(seeds)} | {by_seed(a)} | {by_seed(b)} | "
            f"{interval(two_level_bootstrap(success_cells(a)))}, {interval(two_level_bootstrap(success_cells(b)))} | "
            f"{interval(two_level_bootstrap(paired_cells(b, a)), True)} |")


def near_field_seeds_table():
    """near-field.yaml's down-45 over seeds 1-3 (seed 1 from near-field/, 2 and 3 from
    near-field-seeds.yaml) against compass-depth's seeds 1-3 (near-field/ and the first screen's
    screen-episodes/ on validation; on the development rooms seeds 2 and 3 by hernav eval), seed k
    against seed k, pooled with the two-level bootstrap."""
    nf, ns = os.path.join(HERE, "near-field", "episodes"), os.path.join(HERE, "near-field-seeds", "episodes")
    screen = os.path.join(HERE, "screen-episodes")
    out = ["| set | seeds | compass-depth, by seed | down-45, by seed | pooled: compass-depth, down-45 | "
           "Δ success (down-45 − compass-depth), seed k against seed k |", "|---|---|---|---|---|---|"]
    sets = [("validation rooms", "validation-rooms",
             lambda k: os.path.join(screen, f"compass-depth-seed-{k}-validation-rooms.csv")),
            ("development rooms (rooms/)", "development-rooms",
             lambda k: os.path.join(ns, f"compass-depth-seed-{k}-development-rooms.csv"))]
    for label, name, later in sets:
        level = seed_runs({1: os.path.join(nf, f"compass-depth-{name}.csv"), **{k: later(k) for k in (2, 3)}})
        down = seed_runs({1: os.path.join(nf, f"down-45-{name}.csv"),
                          **{k: os.path.join(ns, f"down-45-seed-{k}-{name}.csv") for k in (2, 3)}})
        row = paired_seeds_row(label, level, down)
        if row:
            out.append(row)
    return "\n".join(out)


def lever_seeds_table(lever, name, folders):
    """A lever's 300-room agent `name` over seeds (`folders`: {seed: the study folder whose
    episodes/ holds it}; seed 1's file is <name>-<set>.csv, the others' <name>-seed-<k>-<set>.csv)
    against the second final agent's seeds 1-5, seed k against seed k over the seeds both have,
    pooled with the two-level bootstrap. rooms-second/ is played with hernav eval for every seed
    but the second final agent's first (final-second.yaml's own hand-made set)."""
    def ep(folder, file):
        return os.path.join(HERE, folder, "episodes", f"{file}.csv")

    def seed_file(k, base, set_file):
        return f"{base}-{set_file}" if k == 1 else f"{base}-seed-{k}-{set_file}"

    out = [f"| set | seeds | second final agent, by seed | with {lever}, by seed | pooled: without, with | "
           "Δ success (with − without), seed k against seed k |", "|---|---|---|---|---|---|"]
    sets = [("validation rooms", "validation-rooms"), ("development rooms (rooms/)", "development-rooms"),
            ("rooms-second/ (opened)", "second-hand-made-rooms")]
    for label, set_file in sets:
        hand = set_file == "second-hand-made-rooms"
        early, late = ("visit-memory", "confirm-way-more") if hand else ("confirm-second", "confirm-second-more")
        second_folders = {1: "final-second", 2: early, 3: early, 4: late, 5: late}
        second = {k: ep(f, "final-second-hand-made-rooms" if hand and k == 1 else seed_file(k, "final-second", set_file))
                  for k, f in second_folders.items()}
        with_lever = {k: ep(f, seed_file(k, name, set_file)) for k, f in folders.items()}
        row = paired_seeds_row(label, seed_runs(second), seed_runs(with_lever))
        if row:
            out.append(row)
    return "\n".join(out)


def visit_seeds_table():
    """final-visits over seeds 1-3 (visit-memory.yaml's seed 1, confirm-visits.yaml's 2 and 3)."""
    return lever_seeds_table("the memory", "final-visits", {1: "visit-memory", 2: "confirm-visits", 3: "confirm-visits"})


def way_seeds_table():
    """final-way over seeds 1-5 (map-way.yaml's seed 1, confirm-way.yaml's 2 and 3,
    confirm-way-more.yaml's 4 and 5)."""
    return lever_seeds_table("the way", "final-way", {1: "map-way", 2: "confirm-way", 3: "confirm-way",
                                                      4: "confirm-way-more", 5: "confirm-way-more"})


def masks_table():
    """What is left when no move can collide: each agent as trained and with every move that
    would collide masked at evaluation (hernav eval --set rl.oracle=true), the agents trained
    with the mask (visit-memory-oracle.yaml), and the map planner (map_planner.py), on the two
    opened hand-made sets. Each cell: success, then the time-outs' share."""
    vm, vo = os.path.join(HERE, "visit-memory", "episodes"), os.path.join(HERE, "visit-memory-oracle", "episodes")
    fs, nf = os.path.join(HERE, "final-second", "episodes"), os.path.join(HERE, "near-field", "episodes")
    mp = os.path.join(HERE, "map-planner")
    second = "second-hand-made-rooms"
    rows = [("down-45, 100 rooms", os.path.join(nf, "down-45-development-rooms.csv"),
             os.path.join(vm, f"down-45-{second}.csv"), "down-45"),
            ("down-45-visits, 100 rooms", os.path.join(vm, "down-45-visits-development-rooms.csv"),
             os.path.join(vm, f"down-45-visits-{second}.csv"), "down-45-visits"),
            ("second final agent, 300 rooms", os.path.join(fs, "final-second-development-rooms.csv"),
             os.path.join(fs, "final-second-hand-made-rooms.csv"), "final-second"),
            ("final-visits, 300 rooms", os.path.join(vm, "final-visits-development-rooms.csv"),
             os.path.join(vm, f"final-visits-{second}.csv"), "final-visits")]

    def cell(path):
        if not os.path.isfile(path):
            return "–"
        r = read_episodes(path)
        return f"{pct(share(r, 'success'))} ({pct(share(r, 'timeout'))})"

    out = ["| agent | development rooms: as it is | masked at evaluation | rooms-second/: as it is | "
           "masked at evaluation |", "|---|---|---|---|---|"]
    for label, dev, hand, name in rows:
        out.append(f"| {label} | {cell(dev)} | {cell(os.path.join(vm, f'{name}-masked-development-rooms.csv'))} | "
                   f"{cell(hand)} | {cell(os.path.join(vm, f'{name}-masked-{second}.csv'))} |")
    for name in ("down-45-oracle", "down-45-visits-oracle"):
        out.append(f"| {name}, trained with the mask, 100 rooms | – | "
                   f"{cell(os.path.join(vo, f'{name}-development-rooms.csv'))} | – | "
                   f"{cell(os.path.join(vo, f'{name}-{second}.csv'))} |")
    out.append(f"| map planner (map_planner.py): no learning, its own map | "
               f"{cell(os.path.join(mp, 'episodes-development-rooms', 'episodes.csv'))} | – | "
               f"{cell(os.path.join(mp, 'episodes-' + second, 'episodes.csv'))} | – |")
    return "\n".join(out)


def map_planner_table():
    """The map planner on each file it played, under both collision rules, with how well its map
    saw the move ahead, and its paired difference to the second final agent (seed 1) there."""
    fs = os.path.join(HERE, "final-second", "episodes")
    files = [("validation rooms", "episodes-validation-rooms", os.path.join(fs, "final-second-validation-rooms.csv")),
             ("development rooms (rooms/)", "episodes-development-rooms",
              os.path.join(fs, "final-second-development-rooms.csv")),
             ("rooms-second/ (opened)", "episodes-second-hand-made-rooms",
              os.path.join(fs, "final-second-hand-made-rooms.csv")),
             ("second test: generated (opened)", "episodes-test-rooms", os.path.join(fs, "final-second-test-rooms.csv"))]
    out = ["| set | episodes | success (a collision fails) | success (collisions not fatal) | SPL | collisions | "
           "time-outs | the move ahead seen blocked: recall, precision | Δ success to the second final agent |",
           "|---|---|---|---|---|---|---|---|---|"]
    # The same planner with a level camera (--pitch-deg 0, the first final agent's), in level-camera/.
    files += [(f"{label}, level camera", os.path.join("level-camera", folder), reference)
              for label, folder, reference in files[1:3]]
    for label, folder, reference in files:
        path = os.path.join(HERE, "map-planner", folder)
        if not os.path.isfile(os.path.join(path, "episodes.csv")):
            continue
        rows = read_episodes(os.path.join(path, "episodes.csv"))
        c, seen = episode_stats(rows), load(os.path.join(path, "perception.json"))
        delta = interval(paired(rows, read_episodes(reference)), True) if os.path.isfile(reference) else "–"
        out.append(f"| {label} | {len(rows)} | {interval(c['success'])} | {interval(c['success_not_fatal'])} | "
                   f"{c['spl']:.2f} | {pct(c['collisions'])} | {pct(c['timeouts'])} | "
                   f"{seen['recall']:.3f}, {seen['precision']:.3f} | {delta} |")
    return "\n".join(out)


def study_hours(*results):
    """CPU-hours of the runs (one thread each), from each experiment's run times, and the peers'."""
    runs = sum(sum(r["seconds"] for c in res["configs"] for r in c["runs"]) for res in results if res) / 3600
    return runs + peer_hours()


def peer_hours():
    return sum(c["result"]["cpu_seconds"] for c in peer_cells()) / 3600


def main():
    screen = load(os.path.join(HERE, "results.json"))
    final_file = os.path.join(HERE, "final", "results.json")
    final = load(final_file) if os.path.isfile(final_file) else None
    confirm_file = os.path.join(HERE, "confirm", "results.json")
    confirm = load(confirm_file) if os.path.isfile(confirm_file) else None
    # Every later experiment's results, for the study's CPU-hours.
    later = [load(f) for f in (os.path.join(HERE, d, "results.json")
                               for d in ("near-field", "collision-depth", "collision-depth-45", "final-second",
                                         "confirm-second", "visit-memory", "visit-memory-oracle",
                                         "confirm-second-more", "confirm-visits", "near-field-seeds", "map-way", "confirm-way",
                                         "confirm-way-more"))
             if os.path.isfile(f)]
    tables = {"validation": validation_table(screen, final, confirm) + f"\n\nCPU-hours of the study's runs: "
                            f"{study_hours(screen, final, confirm, *later):.1f} (one thread per run, the peers' "
                            f"{peer_hours():.1f} included; the shared stages, the "
                            "autoencoder and the rooms, come on top).",
              "test": test_table(final) if final else "(not opened)",
              "peer": peer_table(),
              "stop": stop_table()}
    second_file = os.path.join(HERE, "final-second", "results.json")
    if os.path.isfile(second_file):
        tables["second test"] = second_test_table(load(second_file))
        tables["second against first"] = second_against_first()
    third_file = os.path.join(HERE, "final-third", "results.json")
    if os.path.isfile(third_file):
        tables["third test"] = third_test_table(load(third_file))
        tables["third against second"] = third_against_second()
    if os.path.isdir(os.path.join(HERE, "confirm-second")):
        tables["second seeds"] = second_seeds_table()
    if os.path.isdir(os.path.join(HERE, "visit-memory")):
        tables["visit memory"] = visit_memory_table()
    if os.path.isdir(os.path.join(HERE, "map-way")):
        tables["map way"] = map_way_table()
    if os.path.isdir(os.path.join(HERE, "confirm-way")):
        tables["way seeds"] = way_seeds_table()
    if os.path.isdir(os.path.join(HERE, "confirm-visits")):
        tables["visit seeds"] = visit_seeds_table()
        tables["masks"] = masks_table()
    if os.path.isdir(os.path.join(HERE, "map-planner")):
        tables["map planner"] = map_planner_table()
    if os.path.isdir(os.path.join(HERE, "near-field")):
        tables["near-field"] = near_field_table(final)
    if os.path.isdir(os.path.join(HERE, "near-field-seeds")):
        tables["near-field seeds"] = near_field_seeds_table()
    if "--write" not in sys.argv[1:]:
        for name, text in tables.items():
            print(f"{name}:\n{text}\n")
        return
    readme = os.path.join(HERE, "README.md")
    with open(readme) as f:
        text = f.read()
    for name, table in tables.items():
        begin, end = f"<!-- {name} table: made by tables.py; do not edit by hand -->", f"<!-- end of {name} table -->"
        if begin not in text or end not in text:
            sys.exit(f"tables.py: {readme} has no {name} table markers")
        text = re.sub(re.escape(begin) + ".*?" + re.escape(end), lambda _: begin + "\n" + table + "\n" + end, text,
                      flags=re.S)
    with open(readme, "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
