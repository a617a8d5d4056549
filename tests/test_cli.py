"""The command line: simulate with its outputs, plan, and one-line errors."""

from dgg_drake import cli

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def test_simulate_writes_plots_report_and_replay(tmp_path):
    report, html, plots = tmp_path / "r.json", tmp_path / "r.html", tmp_path / "plots"
    status = cli.main(
        ["simulate", "--duration", "0.2", "--report", str(report), "--html", str(html), "--plots", str(plots)]
    )
    assert status == 0 and report.is_file() and html.is_file()
    names = sorted(p.name for p in plots.iterdir())
    assert {"joints.png", "end_effector_speed.png", "clearance.png", "cost_terms.png"} <= set(names)
    for name in names:
        data = (plots / name).read_bytes()
        assert data.startswith(PNG_SIGNATURE) and len(data) > 5000


def test_cli_errors_are_one_line(tmp_path, capsys):
    assert cli.main(["simulate", str(tmp_path / "missing.yaml")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"dgg-drake simulate: error: scenario file not found: {tmp_path / 'missing.yaml'}"]
    bad = tmp_path / "bad.yaml"
    bad.write_text("objects: [{name: a, color: purpel}]\n")
    assert cli.main(["simulate", str(bad)]) == 2
    assert "objects[0].color" in capsys.readouterr().err
    assert cli.main(["simulate", "--report", str(tmp_path / "no" / "such" / "dir.json")]) == 2
    assert "--report" in capsys.readouterr().err


def test_plan_command_prints_the_numbers(capsys):
    import json

    status = cli.main(["plan", "scenarios/pick_only_yellow.yaml", "--target", "0.75,0.05,0.80", "--json"])
    result = json.loads(capsys.readouterr().out)
    assert status == 0 and result["success"]
    assert result["terminal_position_error_m"] <= 0.01
    assert result["min_clearance_m"] > 0 and result["max_velocity_limit_violation_rad_per_s"] <= 1e-6
    assert cli.main(["plan", "scenarios/pick_only_yellow.yaml", "--target", "1,2"]) == 2
    assert "--target" in capsys.readouterr().err
