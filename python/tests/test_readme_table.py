"""scripts/readme_table.py: the README's results table is what the studies' files give, and the
check fails on a table that differs from them by one figure or lost its markers."""
import os
import subprocess
import sys

from conftest import SOURCE

SCRIPT = os.path.join(SOURCE, "scripts", "readme_table.py")
README = os.path.join(SOURCE, "README.md")


def check(readme):
    return subprocess.run([sys.executable, SCRIPT, "--check", "--readme", str(readme)], capture_output=True, text=True)


def test_the_readmes_table_is_current():
    out = check(README)
    assert out.returncode == 0, out.stderr


def test_a_changed_figure_or_lost_markers_fail_the_check(tmp_path):
    text = open(README).read()
    made = subprocess.run([sys.executable, SCRIPT, "--print"], capture_output=True, text=True, check=True).stdout
    first_row = made.splitlines()[2]
    assert first_row in text
    stale = tmp_path / "stale.md"
    stale.write_text(text.replace(first_row, first_row.replace("%", "% (old)", 1)))
    out = check(stale)
    assert out.returncode == 1 and "not what experiments/ gives" in out.stderr
    unmarked = tmp_path / "unmarked.md"
    unmarked.write_text(text.replace("<!-- end of results table -->", ""))
    out = check(unmarked)
    assert out.returncode == 1 and "expected one" in out.stderr
    # Rewriting mends the stale copy.
    subprocess.run([sys.executable, SCRIPT, "--readme", str(stale)], check=True)
    assert check(stale).returncode == 0


def test_the_readme_and_docs_stay_readable():
    """The README is an entry point (at most 150 lines, 10 KB, no line over 200 characters), each
    page of docs/ a reference of at most 25 KB, and every study folder has its README."""
    lines = open(README, encoding="utf-8").read().splitlines()
    assert len(lines) <= 150 and os.path.getsize(README) <= 10_000
    assert not [i + 1 for i, line in enumerate(lines) if len(line) > 200]
    docs = os.path.join(SOURCE, "docs")
    pages = [os.path.join(docs, p) for p in os.listdir(docs) if p.endswith(".md")]
    assert pages and all(os.path.getsize(p) <= 25_000 for p in pages), sorted(pages)
    experiments = os.path.join(SOURCE, "experiments")
    studies = [d for d in os.listdir(experiments) if os.path.isdir(os.path.join(experiments, d))]
    assert studies and all(os.path.isfile(os.path.join(experiments, d, "README.md")) for d in studies)
