"""The set-up installs locked versions, and the README says which."""

from __future__ import annotations

import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def locked() -> dict[str, str]:
    text = (REPO / "requirements.lock").read_text()
    return {name.lower(): version for name, version in re.findall(r"^([\w.-]+)==([^ \\\n]+)", text, re.M)}


def test_the_readme_names_the_versions_the_lock_holds():
    readme = (REPO / "README.md").read_text()
    named = re.search(r"The lock holds the versions the suite passed with, among them (.*?)\. ", readme, re.S)
    assert named, "the README's set-up no longer says which versions the lock holds"
    pairs = re.findall(r"([\w-]+) (\d[\w.]*)", named.group(1).replace("\n", " "))
    assert len(pairs) >= 3
    assert {name.lower(): version for name, version in pairs}.items() <= locked().items()


def test_the_lock_pins_every_package_with_hashes_and_the_setup_installs_it():
    text = (REPO / "requirements.lock").read_text()
    entries = re.split(r"\n(?=[\w.-]+==)", text.strip())
    assert len(entries) == len(locked()) > 20
    assert all("--hash=sha256:" in entry for entry in entries)
    for name in ("mujoco-core", "pyopengl", "numpy", "pytest"):
        assert name in locked()
    makefile = (REPO / "Makefile").read_text()
    setup = makefile[makefile.index("\nsetup:"):].split("\n\n")[0]
    assert "--require-hashes -r $(LOCK)" in setup and "--no-deps -e ." in setup
    # every worker and sandboxed plug-in would otherwise compile the dependencies again at start
    assert "--compile-bytecode --require-hashes" in setup and "compileall -q sgolam_cli" in setup
