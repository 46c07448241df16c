"""experiments/default-preset/summarise.py's latest_revision: the README's rows and make demo's
plan quote a machine's runs of the revision it measured last, never a mix across revisions."""
import importlib.util
import os

from conftest import SOURCE

PATH = os.path.join(SOURCE, "experiments", "default-preset", "summarise.py")
spec = importlib.util.spec_from_file_location("summarise", PATH)
summarise = importlib.util.module_from_spec(spec)
spec.loader.exec_module(summarise)


def run(revision, seed):
    return {"revision": revision, "seed": seed}


def test_only_the_last_measured_revisions_runs_count():
    older = [run("2eb2525", s) for s in (1, 2, 3)]
    newer = [run("3a6563d", s) for s in (1, 2)]
    assert summarise.latest_revision(older + newer) == newer
    # The last run's revision decides, wherever that revision's other runs are in the list.
    mixed = [run("a", 1), run("b", 1), run("a", 2)]
    assert summarise.latest_revision(mixed) == [run("a", 1), run("a", 2)]
    assert summarise.latest_revision([]) == []
