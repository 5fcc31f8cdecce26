"""The repository stands on its own: no tracked file points outside the clone.

The optional third-party data folder is named in one module only (exo_estimation.optional_data);
nothing refers to briefing material that a clone does not contain (the product brief, reading
notes, issue numbers). `tools/run_tests.sh` also runs the core tests and a demo with that data
hidden.
"""
import re
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
ALLOWED = {"exo_ws/src/exo_estimation/exo_estimation/optional_data.py", "tests/test_self_contained.py"}
# (the names are written with character classes, and the test's examples below are assembled, so
# that this file itself does not name what it forbids)
PATTERN = re.compile(r"\.\./sha[r]ed|sha[r]ed/(notes|reference|realdata|seeds)|PRODUC[T]\.md|seed-erra[t]a|EXO_SHARE[D]"
                     r"|\bissues? \d+|\(issue\b")


def _tracked_files() -> list[str]:
    out = subprocess.run(["git", "ls-files", "-co", "--exclude-standard"], cwd=REPO, capture_output=True, text=True)
    if out.returncode == 0 and out.stdout.strip():
        return out.stdout.split()
    skip = {".git", ".venv", "build", "install", "log", "out", "__pycache__"}
    return [str(p.relative_to(REPO)) for p in REPO.rglob("*") if p.is_file() and not skip & set(p.parts)]


def test_no_file_refers_outside_the_clone():
    hits = []
    for rel in _tracked_files():
        if rel in ALLOWED or not rel.endswith((".py", ".md", ".yaml", ".yml", ".sh", ".txt", ".cfg", ".ini",
                                               ".xml", ".urdf", ".msg", "Makefile", "run")):
            continue
        try:
            text = (REPO / rel).read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError):
            continue
        for n, line in enumerate(text.splitlines(), 1):
            if PATTERN.search(line):
                hits.append(f"{rel}:{n}: {line.strip()[:100]}")
    assert not hits, "references outside the repository:\n" + "\n".join(hits)


def test_the_pattern_catches_what_it_must():
    up, brief = "../" + "shared", "PRODUCT" + ".md"
    for bad in (f"see {up}/notes/x.md", f"{brief} §3", "(issue 7)", "issues 5-7", "EXO_" + "SHARED",
                "shared" + "/realdata/bags", "seed-" + "errata"):
        assert PATTERN.search(bad), bad
    assert not PATTERN.search("the shared folder beside the clone")
