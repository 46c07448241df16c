"""scripts/demo_plan.py's build line: make demo says how long a clean build took on this CPU model
(its last measured revision), else the range over its class's machines, else that none is timed."""
import importlib.util
import os

from conftest import SOURCE

PATH = os.path.join(SOURCE, "scripts", "demo_plan.py")
spec = importlib.util.spec_from_file_location("demo_plan", PATH)
demo_plan = importlib.util.module_from_spec(spec)
spec.loader.exec_module(demo_plan)
study = demo_plan.summarise()


def clone(model, revision, build_s, cpu="AVX2"):
    return {"cpu": cpu, "cpu_model": model, "revision": revision, "build_s": build_s}


CLONES = [clone("Zen 3", "a", 180), clone("Zen 1", "a", 330), clone("Zen 1", "b", 260), clone("Xeon", "a", 150, "AMX")]


def test_this_models_last_revision_decides():
    line = demo_plan.build_line(CLONES, "Zen 1", "AVX2", study.latest_revision)
    assert "~260 s on this CPU (Zen 1, AVX2; 1 run on a bare machine)" in line, line


def test_an_unmeasured_model_gets_its_class_range():
    line = demo_plan.build_line(CLONES, "Zen 4", "AVX2", study.latest_revision)
    assert "180–260 s on this CPU class (AVX2; measured on Zen 1, Zen 3)" in line, line


def test_a_class_without_runs_says_so():
    line = demo_plan.build_line(CLONES, "Sapphire Rapids", "AVX-512", study.latest_revision)
    assert "no clean build timed on this CPU class, AVX-512" in line, line
