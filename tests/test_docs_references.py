"""Every repository file that a docstring or comment in dgg_drake/, tests/ or benchmarks/ names exists.

A reference is a path ending in .md, .sdf, .yaml or .py inside a docstring (any bare string
statement: module, class, function and attribute docstrings) or a `#` comment. It resolves when
some file of the repository has that path, or ends with it ("inference.py" names
dgg_drake/grounding/inference.py; "models/fetch/fetch.sdf" must be exactly that).

NOT_REPOSITORY_FILES are names that are not meant to be repository files (placeholders in usage
lines, files of other projects cited as sources). KNOWN_DANGLING are the references that point
outside the repository today; fix them and shrink the list (the test fails on a stale entry, so the
list cannot outlive the fix).
"""

from __future__ import annotations

import ast
import functools
import io
import re
import tokenize
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
CHECKED_DIRS = (REPO / "dgg_drake", REPO / "tests", REPO / "benchmarks")
SKIPPED_DIRS = {".git", "__pycache__", ".ci-venv", ".venv", "build", "dist"}

# A path: components joined by "/", which a docstring may wrap onto the next line after the slash.
REFERENCE = re.compile(r"(?<![\w./-])((?:[\w.-]+/(?:[ \t]*\n[ \t]*)?)*[\w-][\w.-]*\.(?:md|sdf|yaml|py))(?![\w/-])")

NOT_REPOSITORY_FILES = {
    "SCENARIO.yaml": "placeholder in usage lines",
    "S.yaml": "placeholder in usage lines",
    "api.py": "NLTK's api.py, cited as the pattern",
    "fetch_moveit_config/config/joint_limits.yaml": "Fetch's MoveIt package, cited as the source",
    "joint_limits.yaml": "Fetch's MoveIt package, cited as the source",
    "summary.md": "an output the benchmark runner writes (benchmark branch)",
    "starts.md": "an output dgg-drake evaluate --starts writes",
}

KNOWN_DANGLING: dict[tuple[str, str], str] = {
    # (file, reference): what it should point to. Empty: every reference resolves.
}


def repository_files(root: Path | None = None) -> list[str]:
    """Every file under `root` (the repository) as a POSIX path relative to it (build and cache
    folders skipped)."""
    root = REPO if root is None else root
    files = []
    for path in root.rglob("*"):
        relative = path.relative_to(root)
        if (
            path.is_file()
            and not SKIPPED_DIRS.intersection(relative.parts)
            and not any(part.endswith(".egg-info") for part in relative.parts)
        ):
            files.append(relative.as_posix())
    return files


def docstrings_and_comments(source: str) -> list[tuple[int, str]]:
    """(first line, text) of every bare string statement and every comment of `source`."""
    texts = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant) and isinstance(node.value.value, str):
            texts.append((node.lineno, node.value.value))
    for token in tokenize.generate_tokens(io.StringIO(source).readline):
        if token.type == tokenize.COMMENT:
            texts.append((token.start[0], token.string))
    return texts


def references(source: str) -> list[tuple[int, str]]:
    """(line, path) of every file name in the docstrings and comments of `source`."""
    found = []
    for line, text in docstrings_and_comments(source):
        for match in REFERENCE.finditer(text):
            at = line + text.count("\n", 0, match.start())
            found.append((at, re.sub(r"\s+", "", match.group(1))))
    return found


def resolves(reference: str, files: list[str]) -> bool:
    """Whether some repository file is `reference` or ends with "/" + `reference`."""
    reference = reference.lstrip("./")
    return any(f == reference or f.endswith("/" + reference) for f in files)


@functools.cache
def dangling_references() -> dict[tuple[str, str], list[int]]:
    """(file, reference) -> lines, for every reference in dgg_drake/, tests/ and benchmarks/ that resolves
    to no file."""
    files = repository_files()
    dangling: dict[tuple[str, str], list[int]] = {}
    for path in sorted(path for folder in CHECKED_DIRS for path in folder.rglob("*.py")):
        if "__pycache__" in path.parts:
            continue
        name = path.relative_to(REPO).as_posix()
        for line, reference in references(path.read_text(encoding="utf-8")):
            if reference in NOT_REPOSITORY_FILES or resolves(reference, files):
                continue
            dangling.setdefault((name, reference), []).append(line)
    return dangling


def test_the_checker_finds_a_missing_file_and_accepts_existing_ones():
    source = '''"""Numbers from models/fetch/fetch.sdf and from shared/reference/
    gone_reference.md."""
x = 1  # see inference.py and notes/missing_notes.yaml
y = "a string literal naming absent.md is code, not a docstring"
'''
    files = ["models/fetch/fetch.sdf", "dgg_drake/grounding/inference.py"]
    found = references(source)
    assert [r for _, r in found] == [
        "models/fetch/fetch.sdf",
        "shared/reference/gone_reference.md",
        "inference.py",
        "notes/missing_notes.yaml",
    ]
    assert [r for _, r in found if not resolves(r, files)] == [
        "shared/reference/gone_reference.md",
        "notes/missing_notes.yaml",
    ]
    assert (3, "notes/missing_notes.yaml") in found


def test_a_partial_path_must_match_whole_path_components():
    files = ["dgg_drake/grounding/inference.py", "models/fetch/fetch.sdf"]
    assert resolves("grounding/inference.py", files)
    assert not resolves("rence.py", files)  # a suffix of a name is not a reference to it
    assert not resolves("fetch/other.sdf", files)


def test_every_docstring_and_comment_reference_in_the_package_resolves():
    dangling = dangling_references()
    new = {key: lines for key, lines in dangling.items() if key not in KNOWN_DANGLING}
    assert not new, "references to files that are not in the repository: " + "; ".join(
        f"{file}:{lines[0]} names {reference}" for (file, reference), lines in sorted(new.items())
    )


def test_every_known_dangling_reference_is_still_dangling():
    """When a reference is fixed, its KNOWN_DANGLING entry must go."""
    stale = [key for key in sorted(KNOWN_DANGLING) if key not in dangling_references()]
    assert not stale, "; ".join(
        f"{file} no longer names {reference!r} (or it now resolves): remove it from KNOWN_DANGLING"
        for file, reference in stale
    )
