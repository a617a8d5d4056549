"""The README's scenario example is complete: copied into a file as it stands, `simulate --check`
runs it, tells its story and exits 0 because every check passed."""

import contextlib
import io
import json
import re

from dgg_drake import cli, paths
from dgg_drake.scenario import LoadScenario

PLANNING_LATENCY = "0.3"
"""Each plan takes effect this long after its request [s]: fixed, so the run does not depend on
how busy the machine is."""


def readme_scenario() -> str:
    text = (paths.REPO_DIR / "README.md").read_text(encoding="utf-8")
    section = text[text.index("## Scenario files") :]
    return re.search(r"```yaml\n(.*?)```", section, flags=re.S).group(1)


def test_the_readme_scenario_runs_tells_its_story_and_check_exits_0(tmp_path):
    block = readme_scenario()
    assert "..." not in block
    assert LoadScenario(data=block).name == "my_first_scenario"
    scenario, report = tmp_path / "copied.yaml", tmp_path / "report.json"
    scenario.write_text(block, encoding="utf-8")
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = cli.main(
            ["simulate", str(scenario), "--report", str(report), "--check", "--planning-latency", PLANNING_LATENCY]
        )
    assert status == 0, out.getvalue() + err.getvalue()
    run = json.loads(report.read_text())
    assert run["success"] and run["checks"]["place"]["on"] and run["holding"] is None
    lines = out.getvalue().splitlines()
    said = [line for line in lines if line.lstrip().startswith(("0.00 s", "2.50 s"))]
    assert said[0].startswith('  0.00 s  "put the cube on the table"  ->  put the cube on the table  ->  ')
    assert "planned in" in said[0] and said[1].startswith('  2.50 s  "don\'t put it there"  ->  ')
    table = lines[lines.index(next(line for line in lines if line.startswith("check "))) :]
    assert [row.split()[0] for row in table[1:-1]] == list(run["checks"])
    assert {"place", "avoid", "collision_free"} <= set(run["checks"])
    assert all(row.split()[1] == "passed" for row in table[1:-1])
    assert table[-1] == f"all {len(run['checks'])} checks passed"
