"""`dgg-drake live` read from a pipe, and `dgg-drake plan --html`: what the prompt answers, the
recorded conversation, the planned motion's replay."""

import contextlib
import io
import json
import re
import sys

import yaml

from dgg_drake import cli, paths


def story_of(html_file):
    page = html_file.read_text(encoding="utf-8")
    return json.loads(re.search(r"const story = (\{.*?\});\n", page).group(1).replace("<\\/", "</"))


def run_with_stdin(argv, text, monkeypatch):
    monkeypatch.setattr(sys, "stdin", io.StringIO(text))
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = cli.main(argv)
    return status, out.getvalue(), err.getvalue()


def test_live_answers_each_piped_command_and_records_the_conversation(tmp_path, monkeypatch):
    scene = yaml.safe_load(paths.DEFAULT_SCENARIO.read_text())
    scene["language"] = []  # only what is said live
    scene["expect"] = {"collision_free": True}
    scenario = tmp_path / "quiet.yaml"
    scenario.write_text(yaml.safe_dump(scene))
    record, report = tmp_path / "talk.html", tmp_path / "report.json"
    status, out, err = run_with_stdin(
        [
            "live",
            str(scenario),
            "--no-meshcat",
            "--rate",
            "0",
            "--duration",
            "3",
            "--planning-latency",
            "0.3",
            "--record",
            str(record),
            "--report",
            str(report),
        ],
        "put the cube on the table\n\nzorp the flibber\n",
        monkeypatch,
    )
    assert status == 0, err
    lines = out.splitlines()
    first = next(i for i, line in enumerate(lines) if line.endswith('> "put the cube on the table"'))
    assert lines[first + 1] == "  understood as: put the cube on the table"
    assert lines[first + 2].startswith("  -> placing cube on table; planned in")
    second = next(i for i, line in enumerate(lines) if line.endswith('> "zorp the flibber"'))
    assert second > first + 2 and lines[second + 1] == "  understood as: not understood"
    assert lines[second + 2].startswith("  -> not understood:")
    assert "(end of input: running on to 3.0 s)" in lines
    # At the end of the input it ran on to the duration; the two commands are language events,
    # the second said after the first was answered.
    run = json.loads(report.read_text())
    assert run["sim_time_s"] == 3.0
    said = [(e["time"], e["text"]) for e in run["events"]]
    assert [text for _, text in said] == ["put the cube on the table", "zorp the flibber"]
    assert 0.0 <= said[0][0] < said[1][0] < 3.0
    assert run["events"][0]["plan_success"] is True and run["events"][1]["understood"] is False
    story = story_of(record)
    assert [e["text"] for e in story["events"]] == ["put the cube on the table", "zorp the flibber"]
    assert story["plans"] and story["plans"][0]["start"] >= said[0][0]


def test_plan_html_replays_the_planned_motion(tmp_path, capsys):
    out = tmp_path / "plan.html"
    status = cli.main(
        ["plan", str(paths.DEFAULT_SCENARIO), "--target", "0.7,0.1,0.8", "--avoid", "laptop", "--html", str(out)]
    )
    assert status == 0
    result = json.loads(capsys.readouterr().out)
    story = story_of(out)
    [plan] = story["plans"]
    assert plan["start"] == 0.0 and story["duration"] >= result["duration_s"] - 0.05
    assert {m["kind"] for m in story["markers"]} == {"target", "repulsion"}
    assert story["events"][0]["understood"] == "move the hand to (0.70, 0.10, 0.80) m, away from the laptop"
    assert story["checks"][0] == {"name": "plan", "status": "passed", "details": "message ok"}
