"""Re-run some of mutmut's mutants against some test files, in one process (fast: pydrake and the
test modules are imported once), after `mutmut run` has made the mutants/ tree.

    python benchmarks/recheck_mutants.py tests/test_mutants_mapping.py --mutants survivors.txt

`survivors.txt`: one mutant name a line, as `mutmut results` prints them. Prints `killed NAME` or
`SURVIVED NAME` per mutant. For tests written after a `mutmut run`, whose incremental rerun would
also rerun every mutant of the functions the edited test files covered.
"""

import argparse
import contextlib
import io
import os
import sys
from pathlib import Path

import pytest
from mutmut.mutation.trampoline import set_mutant_under_test


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tests", nargs="+", help="test files")
    parser.add_argument("--mutants", required=True, help="file with one mutant name a line")
    args = parser.parse_args()
    root = Path(__file__).resolve().parent.parent
    tests = [str(Path(t).resolve()) for t in args.tests]
    names = [line.strip() for line in Path(args.mutants).read_text().splitlines() if line.strip()]
    os.chdir(root / "mutants")
    sys.path.insert(0, str(root / "mutants"))  # the mutated package first
    for name in names:
        set_mutant_under_test(name)
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
            code = pytest.main(["-x", "-q", "-p", "no:randomly", "-p", "no:cacheprovider", *tests])
        print(("killed " if code != 0 else "SURVIVED ") + name, flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
