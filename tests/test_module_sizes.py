"""Every module of dgg_drake/ can be read in one sitting: at most MAX_LINES lines (CONTRIBUTING.md, Layout)."""

from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "dgg_drake"
MAX_LINES = 600


def test_no_module_of_the_package_is_longer_than_600_lines():
    lengths = {
        path.relative_to(PACKAGE).as_posix(): len(path.read_text(encoding="utf-8").splitlines())
        for path in PACKAGE.rglob("*.py")
    }
    assert len(lengths) > 50  # the package was found
    too_long = {name: n for name, n in sorted(lengths.items()) if n > MAX_LINES}
    assert not too_long, f"split these by what they do (at most {MAX_LINES} lines): {too_long}"
