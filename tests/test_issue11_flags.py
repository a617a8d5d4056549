"""Issue 11, bounds: a duration flag is finite and at most 3600 s wherever it is given (`benchmark
--max-duration inf` used to be taken as no cap)."""

import pytest

from dgg_drake import cli
from dgg_drake.benchmark import runner


@pytest.mark.parametrize("value", ["inf", "nan", "1e400", "4000", "0", "-1"])
def test_benchmark_max_duration_is_a_bounded_duration(tmp_path, capsys, monkeypatch, value):
    def refuse(*args, **kwargs):
        raise AssertionError("the benchmark started with an unbounded --max-duration")

    monkeypatch.setattr(runner, "run_benchmark", refuse)
    argv = ["benchmark", "--episodes", "1", "--out", str(tmp_path / "b"), "--max-duration", value, "--quiet"]
    assert cli.main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("dgg-drake benchmark: error: --max-duration: "), err
    assert not (tmp_path / "b").exists()
