"""The style settings in pyproject.toml are checked: the repository is as `ruff format` writes it,
`ruff check` passes on it, and the naming rule it checks is CONTRIBUTING.md's (CamelCase only for builders,
monogram names allowed)."""

import subprocess
import sys

import pytest

from dgg_drake.paths import REPO_DIR

pytest.importorskip("ruff", reason="ruff is in the test extra: pip install -e '.[test]'")
PYPROJECT = REPO_DIR / "pyproject.toml"


def _ruff_check(*arguments: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "ruff", "check", "--no-cache", *arguments],
        cwd=REPO_DIR,
        capture_output=True,
        text=True,
        check=False,
    )


def test_ruff_check_passes_on_the_repository():
    result = _ruff_check()
    assert result.returncode == 0, result.stdout + result.stderr


def test_the_repository_is_formatted_by_ruff_format():
    result = subprocess.run(
        [sys.executable, "-m", "ruff", "format", "--check", "--no-cache"],
        cwd=REPO_DIR,
        capture_output=True,
        text=True,
        check=False,
    )
    assert result.returncode == 0, "run `ruff format`:\n" + result.stdout + result.stderr


def test_the_naming_rule_allows_builders_and_monogram_names_and_nothing_else_in_camel_case(tmp_path):
    sample = tmp_path / "sample.py"
    sample.write_text(
        "def MakeThing():\n"  # a builder: allowed
        "    X_WG = 1\n"  # monogram notation: allowed
        "    R_target = 2\n"
        "    return X_WG + R_target\n"
        "\n"
        "\n"
        "def ApplyThing(p_WQ):\n"  # CamelCase that is not a builder: N802
        "    camelCase = p_WQ\n"  # mixed case that is not monogram notation: N806
        "    return camelCase\n"
    )
    result = _ruff_check("--config", str(PYPROJECT), "--select", "N", "--output-format", "concise", str(sample))
    reported = sorted(
        line.split(": ")[1].split()[0] + " " + line.split("`")[1] for line in result.stdout.splitlines() if "`" in line
    )
    assert reported == ["N802 ApplyThing", "N806 camelCase"], result.stdout
