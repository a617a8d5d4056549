"""`dgg-drake evaluate --starts --resume`: an evaluation stopped early goes on where it stopped,
start by start (whole columns first), and refuses the rows of another seed."""

import json
from types import SimpleNamespace

import numpy as np
import pytest

from dgg_drake import evaluation_starts, paths
from dgg_drake.evaluation_starts import evaluate_starts, read_done_rows, start_configuration, write_starts
from dgg_drake.scenario import LoadScenario

FILES = [str(paths.SCENARIOS_DIR / f"{name}.yaml") for name in ("pick_red_on_my_left", "pick_only_yellow")]


@pytest.fixture
def fake_runs(monkeypatch):
    """RunScenario replaced by a record of what was run (name, start configuration)."""
    ran = []

    def run(scenario, grounder, planning_latency):
        q = [scenario.robot.initial_positions[name] for name in evaluation_starts.ARM_JOINT_NAMES]
        ran.append((scenario.name, np.array(q)))
        return SimpleNamespace(name=scenario.name)

    def row(scenario_name, start, q, run):
        return {"scenario": scenario_name, "start": start, "q": [round(float(x), 4) for x in q], "success": True}

    monkeypatch.setattr(evaluation_starts, "RunScenario", run)
    monkeypatch.setattr(evaluation_starts, "start_row", row)
    return ran


def test_the_runs_go_start_by_start_and_resume_skips_what_is_done(fake_runs):
    rows = evaluate_starts(FILES, random_starts=1, grounder=object(), progress=False)
    order = [(r["scenario"], r["start"]) for r in rows]
    assert order == [
        ("pick_red_on_my_left", "tucked"),
        ("pick_only_yellow", "tucked"),
        ("pick_red_on_my_left", "random_0"),
        ("pick_only_yellow", "random_0"),
        ("pick_red_on_my_left", "ready"),
        ("pick_only_yellow", "ready"),
    ]
    scenario = LoadScenario(filename=FILES[1])
    np.testing.assert_allclose(fake_runs[3][1], start_configuration(scenario, "random_0"))
    fake_runs.clear()
    again = evaluate_starts(FILES, random_starts=1, grounder=object(), progress=False, done=rows[:3])
    assert again[:3] == rows[:3]  # kept as they were
    assert [name for name, _ in fake_runs] == ["pick_only_yellow", "pick_red_on_my_left", "pick_only_yellow"]
    assert [(r["scenario"], r["start"]) for r in again] == order
    # A done row of another configuration (another seed's random start) is run again.
    moved = [dict(rows[2], q=[0.0] * 7)]
    fake_runs.clear()
    evaluate_starts(FILES[:1], random_starts=1, grounder=object(), progress=False, done=moved)
    assert len(fake_runs) == 3


def test_resume_reads_its_own_rows_and_refuses_another_seed(tmp_path):
    assert read_done_rows(tmp_path / "starts.json", 0, 3) == []
    row = {"scenario": "s", "start": "tucked", "q": [0.0] * 7, "success": True, "collisions": 0}
    rows = [dict(row, failed_checks={}, first_plan_ms=812.0, first_plan_start="waypoint+ready")]
    write_starts(tmp_path, rows, "dgg-drake evaluate --starts", seed=2, random_starts=3)
    assert read_done_rows(tmp_path / "starts.json", 2, 3) == rows
    markdown = (tmp_path / "starts.md").read_text(encoding="utf-8")
    assert "| s | ok, 0, 812 |" in markdown
    assert "the unfolds through the waypoint (start waypoint+...) (1 plans): median 812 ms, max 812 ms" in markdown
    with pytest.raises(ValueError, match="--seed 2 --random-starts 3, not --seed 0 --random-starts 3"):
        read_done_rows(tmp_path / "starts.json", 0, 3)
    (tmp_path / "starts.json").write_text(json.dumps({"rows": rows}), encoding="utf-8")
    with pytest.raises(ValueError, match="is not the starts.json of an evaluation"):
        read_done_rows(tmp_path / "starts.json", 0, 3)


def test_resume_without_starts_is_one_line_and_exit_2(capsys):
    from dgg_drake.cli import main

    assert main(["evaluate", "--resume", "--out", "/tmp/never_written_by_this_test"]) == 2
    assert capsys.readouterr().err.strip() == "dgg-drake evaluate: error: --resume goes with --starts"
