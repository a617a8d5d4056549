"""Splits the hand-written evaluation items into dev.yaml and test.yaml, stratified by scene.

Run once, after every item was written and before anything was scored (see README.md):

    python benchmarks/language_eval/split.py SOURCE_DIR     # writes dev.yaml and test.yaml here
    python benchmarks/language_eval/split.py --check        # the halves are what the split gives

SOURCE_DIR holds YAML files of the form ``{scene: <default scene>, items: [...]}``; an item
without `scene`, `holding` or `context` gets the file's scene, null and [] respectively. Items are
grouped by stratum: their scene, and whether the robot should act on them ("abstain" when the
expectation is `understood: false` or `ambiguous: true`, else "act"). Within each stratum the items
are sorted by sha256(SEED + ":" + id) and dealt alternately to the two halves; each stratum's first
item goes to the half that is smaller so far (dev on a tie), strata taken in sorted order. The
assignment depends on nothing but the ids, scenes and that one bit of the expectation, so `--check`
recomputes it from the union of the two halves and compares.
"""

from __future__ import annotations

import hashlib
import sys
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
SEED = "dgg-drake-language-eval-0"
HALVES = ("dev", "test")
ITEM_KEYS = ("id", "scene", "voice", "tags", "holding", "context", "text", "expect")


def stratum(item: dict) -> tuple[str, str]:
    """The item's scene and whether the robot should act on it."""
    expect = item["expect"]
    abstain = expect.get("understood") is False or expect.get("ambiguous") is True
    return item["scene"], "abstain" if abstain else "act"


def assign(items: list[dict]) -> dict[str, str]:
    """Maps each item id to "dev" or "test"."""
    strata: dict[tuple[str, str], list[str]] = {}
    for item in items:
        strata.setdefault(stratum(item), []).append(item["id"])
    sizes = {half: 0 for half in HALVES}
    halves = {}
    for key in sorted(strata):
        ids = sorted(strata[key], key=lambda i: hashlib.sha256(f"{SEED}:{i}".encode()).hexdigest())
        first = 0 if sizes["dev"] <= sizes["test"] else 1
        for k, item_id in enumerate(ids):
            half = HALVES[(first + k) % 2]
            halves[item_id] = half
            sizes[half] += 1
    return halves


def read_sources(source_dir: Path) -> list[dict]:
    """The items of every *.yaml in source_dir (sorted by file name), with defaults filled in."""
    items = []
    for path in sorted(source_dir.glob("*.yaml")):
        tree = yaml.safe_load(path.read_text(encoding="utf-8"))
        for raw in tree["items"]:
            item = {"scene": tree.get("scene"), "holding": None, "context": [], **raw}
            unknown = set(item) - set(ITEM_KEYS)
            if unknown:
                raise SystemExit(f"{path}: item {raw.get('id')!r} has unknown keys {sorted(unknown)}")
            items.append({key: item.get(key) for key in ITEM_KEYS})
    return items


def dump(items: list[dict], half: str) -> str:
    header = (
        f"# The {half} half of the human-style language evaluation set (README.md). "
        "Written by split.py;\n"
        "# never edit, move or re-split items "
        "(README.md says which fixes are allowed and lists them).\n"
    )
    body = yaml.safe_dump({"items": items}, sort_keys=False, default_flow_style=None, width=1000, allow_unicode=True)
    return header + body


def load_half(half: str, root: Path = HERE) -> list[dict]:
    return yaml.safe_load((root / f"{half}.yaml").read_text(encoding="utf-8"))["items"]


def check(root: Path = HERE) -> list[str]:
    """Problems with the split on disk (none when the halves are what assign() gives)."""
    halves = {half: load_half(half, root) for half in HALVES}
    expected = assign([item for half in HALVES for item in halves[half]])
    return [
        f"{half}.yaml: item {item['id']} belongs in {expected[item['id']]}.yaml by the split"
        for half in HALVES
        for item in halves[half]
        if expected[item["id"]] != half
    ]


def main(argv: list[str]) -> int:
    if argv == ["--check"]:
        problems = check()
        for problem in problems:
            print(problem)
        print("split: ok" if not problems else f"split: {len(problems)} problems")
        return 1 if problems else 0
    if len(argv) != 1 or not Path(argv[0]).is_dir():
        print("usage: split.py SOURCE_DIR | split.py --check", file=sys.stderr)
        return 2
    items = read_sources(Path(argv[0]))
    halves = assign(items)
    for half in HALVES:
        chosen = [item for item in items if halves[item["id"]] == half]
        (HERE / f"{half}.yaml").write_text(dump(chosen, half), encoding="utf-8")
        print(f"{half}.yaml: {len(chosen)} items")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
