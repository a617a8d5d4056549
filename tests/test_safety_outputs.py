"""Output files: checked before any work starts, written atomically, never touched by a failed run."""

import json
import os

import pytest

from dgg_drake import cli, simulation
from dgg_drake.grounding import model_io
from dgg_drake.output_files import (
    OutputError,
    StagedOutputs,
    atomic_path,
    check_output_dir,
    check_output_file,
    replace_directory,
    write_text_atomic,
)

OLD = b"old output \x00\xff kept byte for byte\n"
SHORT_SCENARIO = "scenarios/put_cube_slowly.yaml"


@pytest.fixture
def no_simulation(monkeypatch):
    """Fails the test if a simulation starts (the outputs must be refused before)."""

    def refuse(*args, **kwargs):
        raise AssertionError("the simulation ran although an output path was bad")

    monkeypatch.setattr(simulation, "RunScenario", refuse)


def _error_line(capsys) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    return err[0]


@pytest.mark.parametrize("flag", ["--report", "--html"])
def test_an_output_whose_parent_is_a_file_is_refused_before_the_run(tmp_path, capsys, no_simulation, flag):
    a_file = tmp_path / "a_file"
    a_file.write_bytes(OLD)
    assert cli.main(["simulate", SHORT_SCENARIO, flag, str(a_file / "out.json")]) == 2
    line = _error_line(capsys)
    assert flag in line and "is not a folder" in line and str(a_file) in line
    assert a_file.read_bytes() == OLD


def test_a_directory_in_place_of_the_report_is_refused_before_the_run(tmp_path, capsys, no_simulation):
    (tmp_path / "report.json").mkdir()
    assert cli.main(["simulate", SHORT_SCENARIO, "--report", str(tmp_path / "report.json")]) == 2
    assert "is a directory" in _error_line(capsys)


def test_a_folder_where_nothing_can_be_created_is_refused_even_for_root(capsys, no_simulation):
    # sysfs refuses to create files for every user, root included (os.access would say yes to root).
    if not os.path.isdir("/sys/kernel"):
        pytest.fail("this test needs Linux's /sys")
    assert cli.main(["simulate", SHORT_SCENARIO, "--report", "/sys/dgg_report.json"]) == 2
    line = _error_line(capsys)
    assert "--report /sys/dgg_report.json: cannot write in the folder /sys" in line


def test_the_input_is_not_an_output(tmp_path, capsys, no_simulation):
    scenario = tmp_path / "s.yaml"
    scenario.write_bytes(open(SHORT_SCENARIO, "rb").read())
    before = scenario.read_bytes()
    assert cli.main(["simulate", str(scenario), "--report", str(scenario)]) == 2
    assert "is an input" in _error_line(capsys)
    assert scenario.read_bytes() == before


@pytest.mark.parametrize("duration", ["inf", "nan", "3600.5", "1e400"])
def test_unbounded_durations_are_refused(capsys, no_simulation, duration):
    status = cli.main(["simulate", SHORT_SCENARIO, "--duration", duration])
    assert status == 2
    assert "duration" in capsys.readouterr().err


def test_a_failing_run_leaves_every_old_output_intact(tmp_path, monkeypatch, capsys):
    report, html, plots = tmp_path / "r.json", tmp_path / "r.html", tmp_path / "plots"
    plots.mkdir()
    for path in (report, html, plots / "joints.png"):
        path.write_bytes(OLD)

    def run_then_fail(scenario, *, html=None, duration=None, **kwargs):
        html.write_text("<html>half a replay", encoding="utf-8")  # written to its temporary place
        raise RuntimeError("the simulator gave up")

    monkeypatch.setattr(simulation, "RunScenario", run_then_fail)
    status = cli.main(["simulate", SHORT_SCENARIO, "--report", str(report), "--html", str(html), "--plots", str(plots)])
    assert status == 2 and "the simulator gave up" in _error_line(capsys)
    assert report.read_bytes() == OLD and html.read_bytes() == OLD
    assert (plots / "joints.png").read_bytes() == OLD
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plots", "r.html", "r.json"]  # no temporaries left


def test_a_full_disk_during_a_write_leaves_the_old_file(tmp_path, monkeypatch):
    target = tmp_path / "report.json"
    target.write_bytes(OLD)

    def full_disk(fd):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fsync", full_disk)
    with pytest.raises(OSError, match="No space"):
        write_text_atomic(target, "new text")
    assert target.read_bytes() == OLD
    assert [p.name for p in tmp_path.iterdir()] == ["report.json"]


def test_an_oserror_is_one_line_naming_the_path(tmp_path, monkeypatch, capsys):
    from dgg_drake import output_files

    def refuse(source, destination):
        raise PermissionError(13, "Permission denied", str(destination))

    monkeypatch.setattr(output_files.os, "replace", refuse)
    status = cli.main(["simulate", SHORT_SCENARIO, "--duration", "0.05", "--report", str(tmp_path / "r.json")])
    line = _error_line(capsys)
    assert (
        status == 2
        and line == f"dgg-drake simulate: error: cannot write or read {tmp_path / 'r.json'}: Permission denied"
    )


def test_atomic_writes_keep_the_suffix_and_the_mode(tmp_path):
    target = tmp_path / "graph.svg"
    target.write_text("old")
    os.chmod(target, 0o640)
    with atomic_path(target) as temporary:
        assert temporary.suffix == ".svg" and temporary.parent == tmp_path
        temporary.write_text("new")
        assert target.read_text() == "old"
    assert target.read_text() == "new" and (target.stat().st_mode & 0o777) == 0o640


def test_staged_outputs_appear_together_or_not_at_all(tmp_path):
    with StagedOutputs() as staged:
        staged.file(tmp_path / "a.txt").write_text("a")
        (staged.directory(tmp_path / "d") / "x.png").write_bytes(b"x")
        assert sorted(p.name for p in tmp_path.iterdir() if not p.name.startswith(".")) == []
    assert (tmp_path / "a.txt").read_text() == "a" and (tmp_path / "d" / "x.png").read_bytes() == b"x"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt", "d"]


def test_check_output_paths(tmp_path):
    assert check_output_file(tmp_path / "new.json", "--report") == tmp_path / "new.json"
    assert check_output_dir(tmp_path / "new_dir", "--plots") == tmp_path / "new_dir"
    with pytest.raises(OutputError, match="--plots .*: the folder .* does not exist"):
        check_output_dir(tmp_path / "missing" / "plots", "--plots")
    (tmp_path / "file").write_text("x")
    with pytest.raises(OutputError, match="exists and is not a folder"):
        check_output_dir(tmp_path / "file", "--out")
    with pytest.raises(OutputError, match="the file name is empty"):
        check_output_file("", "--report")


def test_a_model_directory_is_replaced_whole_or_not_at_all(tmp_path):
    model = tmp_path / "model"
    model_io.write_model_files(model, {"words": ["a"]}, {"w": [1.0, 2.0]}, {"tagger": 1})
    before = {p.name: p.read_bytes() for p in model.iterdir()}
    assert sorted(before) == sorted(model_io.MODEL_FILES)

    def fail_half_way(folder):
        (folder / model_io.MODEL_JSON).write_text("{}")
        raise OSError(28, "No space left on device")

    with pytest.raises(OSError):
        replace_directory(model, fail_half_way)
    assert {p.name: p.read_bytes() for p in model.iterdir()} == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["model"]

    model_io.write_model_files(model, {"words": ["b"]}, {"w": [3.0]}, {"tagger": 2})
    assert json.loads((model / model_io.MODEL_JSON).read_text())["words"] == ["b"]
    assert json.loads((model / model_io.TAGGER_JSON).read_text()) == {"tagger": 2}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["model"]


def test_train_refuses_a_folder_that_is_not_a_model(tmp_path, capsys):
    (tmp_path / "notes.txt").write_bytes(OLD)
    assert cli.main(["train", "--samples", "10", "--out", str(tmp_path), "--quiet"]) == 2
    assert "holds other files than a model (notes.txt)" in _error_line(capsys)
    assert (tmp_path / "notes.txt").read_bytes() == OLD


def test_evaluate_checks_its_folder_first(tmp_path, capsys):
    (tmp_path / "out").write_bytes(OLD)
    assert cli.main(["evaluate", "--out", str(tmp_path / "out"), "--no-table-one"]) == 2
    assert "--out" in _error_line(capsys) and (tmp_path / "out").read_bytes() == OLD


def test_a_good_run_replaces_the_old_report(tmp_path):
    report = tmp_path / "r.json"
    report.write_bytes(OLD)
    assert cli.main(["simulate", SHORT_SCENARIO, "--duration", "0.05", "--report", str(report)]) == 0
    assert json.loads(report.read_text())["scenario"] == "put_cube_slowly"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.json"]


def test_train_replaces_a_calibrated_model_and_says_its_calibration_is_gone(tmp_path, capsys):
    for name in ("model.json", "model.npz", "tagger.json", "calibration.json"):
        (tmp_path / name).write_bytes(OLD)
    assert cli.main(["train", "--samples", "10", "--out", str(tmp_path), "--quiet"]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["model.json", "model.npz", "tagger.json"]
    assert (tmp_path / "model.npz").read_bytes() != OLD
    assert "its calibration.json was fitted to the old model and is not kept" in capsys.readouterr().err
