"""The package keeps its plan (docs/architecture in /work/shared/spec): imports point down the
flow cli -> eval -> agents -> task -> sim -> world, agents see only the task's contract, and no
two modules import each other, even through a function-level import."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "sgolam_cli"
LAYERS = ("world", "sim", "task", "agents", "eval", "cli")  # lowest first
SHARED = {"categories", "embodiment", "errors", "field_reader", "json_files", "shown_text", "user_files"}  # below every layer; import no layer
CONTRACT = "sgolam_cli.task.spec"  # the one module of the task that agents may import


def module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports_of(path: Path) -> set[str]:
    """Every sgolam_cli module a file imports, at the top or inside a function."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.startswith("sgolam_cli")}
        elif isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("sgolam_cli"):
            found.add(node.module)
    return found


def layer_of(module: str) -> str:
    """'world', ..., 'cli', 'shared' for the top-level helpers, or 'package' for sgolam_cli."""
    parts = module.split(".")
    if len(parts) == 1:
        return "package"
    if parts[1] in SHARED:
        return "shared"
    return parts[1]


GRAPH = {module_name(p): imports_of(p) for p in sorted(PACKAGE.rglob("*.py"))}


def allowed(importer: str, imported: str) -> bool:
    """The plan's rule for one import edge."""
    source, target = layer_of(importer), layer_of(imported)
    if target == "package":
        return True  # sgolam_cli/__init__ holds only the version
    if source == "shared":
        return target == "shared"
    if target == "shared":
        return True
    if source == "agents" and target in ("world", "sim", "task"):
        return imported == CONTRACT  # agents see observations and the contract only
    return LAYERS.index(target) <= LAYERS.index(source)


def test_every_layer_is_known():
    unknown = {m for m in GRAPH if layer_of(m) not in (*LAYERS, "shared", "package")}
    assert not unknown, f"modules outside the plan's layers: {sorted(unknown)}"


def test_imports_point_down_the_flow():
    wrong = [f"{a} imports {b}" for a, targets in GRAPH.items() for b in sorted(targets) if not allowed(a, b)]
    assert not wrong, "imports against the plan (cli -> eval -> agents -> task -> sim -> world):\n" + "\n".join(wrong)


def test_no_import_cycles():
    """Depth-first search over module -> imported module (a package import counts as its __init__)."""
    known = set(GRAPH)
    edges = {m: sorted(t for t in targets if t in known and t != m) for m, targets in GRAPH.items()}
    state: dict[str, int] = {}  # 1 on the stack, 2 done
    stack: list[str] = []
    cycles = []

    def visit(m: str) -> None:
        state[m] = 1
        stack.append(m)
        for t in edges[m]:
            if state.get(t) == 1:
                cycles.append(" -> ".join(stack[stack.index(t):] + [t]))
            elif t not in state:
                visit(t)
        stack.pop()
        state[m] = 2

    for m in sorted(edges):
        if m not in state:
            visit(m)
    assert not cycles, "import cycles:\n" + "\n".join(cycles)


MAX_MODULES_PER_FOLDER = 15  # the plan's "about a dozen": past it, a folder shows its parts as sub-packages


def crowded_folders(package: Path, limit: int = MAX_MODULES_PER_FOLDER) -> list[str]:
    """Folders of the package that hold more than ``limit`` modules at their top."""
    counts = {}
    for p in package.rglob("*.py"):
        if p.name != "__init__.py":
            counts[p.parent] = counts.get(p.parent, 0) + 1
    return sorted(f"{d.relative_to(package.parent)}: {n} modules" for d, n in counts.items() if n > limit)


def test_folders_show_their_parts():
    assert not crowded_folders(PACKAGE), "folders to split into sub-packages:\n" + "\n".join(crowded_folders(PACKAGE))


def test_a_crowded_folder_is_found(tmp_path):
    """The check above can fail: a folder of 16 modules is named, one of 15 is not."""
    for name, n in (("crowded", 16), ("fine", 15)):
        (tmp_path / "pkg" / name).mkdir(parents=True)
        for i in range(n):
            (tmp_path / "pkg" / name / f"m{i}.py").write_text("")
    assert crowded_folders(tmp_path / "pkg") == ["pkg/crowded: 16 modules"]


@pytest.mark.parametrize("importer, imported, ok", [
    ("sgolam_cli.world.mjcf.builder", "sgolam_cli.sim.renderer", False),
    ("sgolam_cli.task.multion", "sgolam_cli.agents.base", False),
    ("sgolam_cli.agents.baselines", "sgolam_cli.task.multion", False),
    ("sgolam_cli.agents.baselines", "sgolam_cli.task.spec", True),
    ("sgolam_cli.eval.runner", "sgolam_cli.task.multion", True),
    ("sgolam_cli.embodiment", "sgolam_cli.world.layout", False),
])
def test_the_rule_itself(importer, imported, ok):
    """The checks above can fail: known-bad edges are refused, known-good ones allowed."""
    assert allowed(importer, imported) is ok
