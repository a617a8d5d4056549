"""Issue 11, outputs: a full disk is one line naming the output it stopped (a stream's write names no
file, so the message used to be a bare "[Errno 28] No space left on device"); an empty output name
is refused, not taken for "no output"; calibrate checks where its fit goes before grounding; live
replaces its replay and report together or not at all."""

import errno
import os
import shutil

import numpy as np
import pytest

from dgg_drake import cli, live, narration, simulation
from dgg_drake.grounding import calibration, commands, model_io
from dgg_drake.output_files import StagedOutputs, write_text_atomic
from dgg_drake.paths import DEFAULT_GROUNDING_MODEL_DIR, SCENARIOS_DIR

OLD = b"old output \x00\xff kept byte for byte\n"
SCENARIO = str(SCENARIOS_DIR / "put_cube_slowly.yaml")


def disk_full():
    return OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))  # as a stream's write raises it: no file name


def _error_line(capsys) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    return err[0]


@pytest.fixture
def old_outputs(tmp_path):
    report, html = tmp_path / "r.json", tmp_path / "r.html"
    report.write_bytes(OLD)
    html.write_bytes(OLD)
    return report, html


def test_a_full_disk_while_the_replay_is_written_names_the_replay(tmp_path, monkeypatch, capsys, old_outputs):
    report, html = old_outputs

    def run_until_the_disk_is_full(scenario, *, html=None, **kwargs):
        with open(html, "w", encoding="utf-8") as stream:
            stream.write("<html>half a replay")
            raise disk_full()

    monkeypatch.setattr(simulation, "RunScenario", run_until_the_disk_is_full)
    status = cli.main(["simulate", SCENARIO, "--report", str(report), "--html", str(html)])
    line = _error_line(capsys)
    assert status == 2
    assert line == f"dgg-drake simulate: error: cannot write or read {html}: No space left on device"
    assert report.read_bytes() == OLD and html.read_bytes() == OLD
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.html", "r.json"]  # no temporaries left


def test_staged_outputs_name_the_one_being_written(tmp_path):
    with pytest.raises(OSError) as error:
        with StagedOutputs() as staged:
            staged.file(tmp_path / "a.json").write_text("a whole file")
            folder = staged.directory(tmp_path / "plots")
            os.utime(staged.file(tmp_path / "b.html"), ns=(1, 1))  # created, never written
            (folder / "joints.png").write_bytes(b"half")
            raise disk_full()
    assert error.value.filename == str(tmp_path / "plots") and error.value.errno == errno.ENOSPC
    assert list(tmp_path.iterdir()) == []


def test_write_text_atomic_names_its_file_on_a_full_disk(tmp_path, monkeypatch):
    target = tmp_path / "report.json"
    target.write_bytes(OLD)

    def full(fd):
        raise disk_full()

    monkeypatch.setattr(os, "fsync", full)
    with pytest.raises(OSError) as error:
        write_text_atomic(target, "new")
    assert error.value.filename == str(target) and target.read_bytes() == OLD


def test_other_errors_keep_their_own_file_name(tmp_path):
    with pytest.raises(FileNotFoundError) as error:
        with StagedOutputs() as staged:
            staged.file(tmp_path / "a.json").write_text("a")
            open(tmp_path / "missing" / "input.txt")
    assert error.value.filename == str(tmp_path / "missing" / "input.txt")


def test_train_on_a_full_disk_names_the_model_folder_and_keeps_the_old_model(tmp_path, monkeypatch, capsys):
    model = tmp_path / "model"
    model_io.write_model_files(model, {"words": ["a"]}, {"w": [1.0, 2.0]}, {"tagger": 1})
    before = {p.name: p.read_bytes() for p in model.iterdir()}

    def savez_on_a_full_disk(path, **arrays):
        with open(path, "wb") as stream:
            stream.write(b"PK\x03\x04 half")
            raise disk_full()

    def train_and_save(samples, seed, out_dir, progress=True):
        model_io.write_model_files(out_dir, {"words": ["b"]}, {"w": [3.0]}, {"tagger": 2})

    monkeypatch.setattr(np, "savez_compressed", savez_on_a_full_disk)
    monkeypatch.setattr(commands, "train_model", train_and_save)
    assert cli.main(["train", "--samples", "10", "--out", str(model), "--quiet"]) == 2
    assert _error_line(capsys) == f"dgg-drake train: error: cannot write or read {model}: No space left on device"
    assert {p.name: p.read_bytes() for p in model.iterdir()} == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["model"]


@pytest.fixture
def nothing_runs(monkeypatch):
    """Fails the test if a command gets past its checks."""

    def refuse(*args, **kwargs):
        raise AssertionError("the command started although an output name was empty")

    monkeypatch.setattr(simulation, "RunScenario", refuse)
    monkeypatch.setattr(live, "LiveSession", refuse)
    monkeypatch.setattr(commands, "ground_texts", refuse)
    from dgg_drake.planning import commands as planning_commands

    monkeypatch.setattr(planning_commands, "plan_command", refuse)


@pytest.mark.parametrize(
    "argv, message",
    [
        (["simulate", SCENARIO, "--report", ""], "--report: the file name is empty"),
        (["simulate", SCENARIO, "--html", ""], "--html: the file name is empty"),
        (["simulate", SCENARIO, "--plots", ""], "--plots: the folder name is empty"),
        (["live", SCENARIO, "--no-meshcat", "--record", ""], "--record: the file name is empty"),
        (["live", SCENARIO, "--no-meshcat", "--report", ""], "--report: the file name is empty"),
        (["plan", SCENARIO, "--target", "0.7,0,0.9", "--html", ""], "--html: the file name is empty"),
        (["ground", "--scenario", SCENARIO, "--text", "stop", "--graph", ""], "--graph: the file name is empty"),
    ],
)
def test_an_empty_output_name_is_refused_before_any_work(capsys, nothing_runs, argv, message):
    assert cli.main(argv) == 2
    assert _error_line(capsys) == f"dgg-drake {argv[0]}: error: {message}"


def test_calibrate_checks_where_the_fit_goes_before_grounding(tmp_path, monkeypatch, capsys):
    model = tmp_path / "model"
    shutil.copytree(DEFAULT_GROUNDING_MODEL_DIR, model)
    (model / calibration.CALIBRATION_JSON).unlink()
    (model / calibration.CALIBRATION_JSON).mkdir()  # where the fit would be written

    def refuse(*args, **kwargs):
        raise AssertionError("the items were grounded although the fit could not be written")

    monkeypatch.setattr(calibration, "calibration_data", refuse)
    items = tmp_path / "items.yaml"
    items.write_text("[]\n")
    assert cli.main(["calibrate", "--items", str(items), "--model", str(model)]) == 2
    line = _error_line(capsys)
    assert line.startswith(
        f"dgg-drake calibrate: error: --model {model / calibration.CALIBRATION_JSON}: is a directory"
    )


class _FakeSession:
    """Stands in for a LiveSession: writes its whole replay."""

    def __init__(self, scenario, meshcat, **kwargs):
        pass

    def write_replay(self, filename, report):
        with open(filename, "w", encoding="utf-8") as stream:
            stream.write("<html>a new replay</html>")


def test_live_replaces_its_replay_and_report_together_or_not_at_all(tmp_path, monkeypatch, capsys, old_outputs):
    report, html = old_outputs
    unwritable = {"events": []}
    unwritable["itself"] = unwritable  # json.dumps: ValueError, after the replay was written

    monkeypatch.setattr(live, "LiveSession", _FakeSession)
    monkeypatch.setattr(live, "run_conversation", lambda *args, **kwargs: unwritable)
    monkeypatch.setattr(narration, "story_lines", lambda report: [])
    status = cli.main(["live", SCENARIO, "--no-meshcat", "--record", str(html), "--report", str(report)])
    assert status == 2 and "Circular reference" in _error_line(capsys)
    assert report.read_bytes() == OLD and html.read_bytes() == OLD  # the replay was not replaced alone
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.html", "r.json"]


def test_the_report_and_the_replay_may_not_be_one_file(tmp_path, capsys, nothing_runs):
    same = tmp_path / "out"
    same.write_bytes(OLD)
    assert cli.main(["simulate", SCENARIO, "--report", str(same), "--html", str(tmp_path / "." / "out")]) == 2
    assert _error_line(capsys) == f"dgg-drake simulate: error: --report and --html name the same file {same}"
    assert same.read_bytes() == OLD
