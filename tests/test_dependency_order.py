"""dgg_drake's imports run one way, down the layers of docs/design.md (Dependencies run one way).

Every `from dgg_drake... import` and `import dgg_drake...` statement, also inside functions, is
read from the source (nothing is imported), so a new upward import fails here by name.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "dgg_drake"

LAYERS = {
    "vocabulary": 0,
    "paths": 0,
    "output_files": 0,
    "costs": 0,
    "world": 0,
    "scenario_files": 0,
    "narration": 0,
    "replay_overlay": 0,
    "replay_browser": 0,
    "scenario": 1,
    "fetch": 1,
    "grounding": 2,
    "mapping": 2,
    "planning": 2,
    "metrics": 2,
    "plots": 2,
    "systems": 3,
    "diagram": 4,
    "replay": 5,
    "simulation": 6,
    "evaluation": 7,
    "evaluation_starts": 7,
    "benchmark": 7,
    "live": 7,
    "cli": 8,
}
"""Each top-level module or package of dgg_drake and its layer in docs/design.md."""

KNOWN_UPWARD = {
    ("grounding/commands.py", "systems"): "start_grasp belongs below both (by fetch or world)",
}
"""Imports that run up the layers today; fix them and shrink this list."""


def unit_of(module: str) -> str:
    """The top-level module or package of a dotted dgg_drake module name."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else ""


def imported_units(path: Path) -> set[str]:
    """The dgg_drake top-level units `path` imports from."""
    units = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            if node.module == "dgg_drake":
                units.update(alias.name for alias in node.names)
            elif node.module.startswith("dgg_drake."):
                units.add(unit_of(node.module))
        elif isinstance(node, ast.Import):
            units.update(unit_of(a.name) for a in node.names if a.name.startswith("dgg_drake."))
    return units


def upward_imports() -> dict[tuple[str, str], str]:
    """(file, imported unit) -> description, for every import of a higher or unlisted layer."""
    found = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        relative = path.relative_to(PACKAGE)
        if relative.name == "__init__.py" and len(relative.parts) == 1:
            continue
        unit = relative.parts[0].removesuffix(".py")
        for imported in imported_units(path) - {unit}:
            if unit not in LAYERS or imported not in LAYERS:
                found[(relative.as_posix(), imported)] = f"{unit} or {imported} has no layer"
            elif LAYERS[imported] >= LAYERS[unit]:
                found[(relative.as_posix(), imported)] = (
                    f"layer {LAYERS[unit]} ({unit}) imports layer {LAYERS[imported]} ({imported})"
                )
    return found


def test_the_reader_sees_function_level_and_package_imports(tmp_path):
    source = tmp_path / "x.py"
    source.write_text(
        "from dgg_drake import fetch, paths\n"
        "def f():\n    from dgg_drake.systems.scene_objects import top_down_grasp\n"
        "import dgg_drake.planning.optimizer\nimport numpy\n"
    )
    assert imported_units(source) == {"fetch", "paths", "systems", "planning"}


def test_every_module_has_a_layer():
    units = {p.relative_to(PACKAGE).parts[0].removesuffix(".py") for p in PACKAGE.rglob("*.py")}
    missing = sorted(units - {"__init__"} - set(LAYERS))
    assert not missing, "add these to LAYERS and docs/design.md: " + ", ".join(missing)


def test_no_module_imports_from_its_own_or_a_higher_layer():
    new = {k: v for k, v in upward_imports().items() if k not in KNOWN_UPWARD}
    assert not new, "imports against docs/design.md's layers: " + "; ".join(
        f"dgg_drake/{file} imports {unit} ({why})" for (file, unit), why in sorted(new.items())
    )


@pytest.mark.parametrize("key", sorted(KNOWN_UPWARD))
def test_a_known_upward_import_is_still_there(key):
    assert key in upward_imports(), f"{key} is gone: remove it from KNOWN_UPWARD"
