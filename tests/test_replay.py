"""The HTML replay is one self-contained file with the scene, the path and the captions."""

import json
import re

from dgg_drake import paths
from dgg_drake.scenario import LoadScenario
from dgg_drake.simulation import RunScenario


def test_replay_is_self_contained_and_has_the_language(tmp_path):
    scenario = LoadScenario(filename=paths.DEFAULT_SCENARIO)
    out = tmp_path / "replay.html"
    run = RunScenario(scenario, html=out, duration=0.3, planning_latency=0.3)
    page = out.read_text(encoding="utf-8")
    # No script or stylesheet is fetched from anywhere: everything is inline.
    assert not re.search(r"<script[^>]+src=", page)
    assert not re.search(r"<link[^>]+href=", page)
    # The scene and the recording travel inside the page as base64-encoded Meshcat commands.
    commands = re.findall(r'fetch\("data:application/octet-binary;base64,([A-Za-z0-9+/=]+)"\)', page)
    assert len(commands) > 10 and sum(map(len, commands)) > 50_000
    assert "dgg-caption" in page
    story = json.loads(re.search(r"const story = (\{.*?\});\n", page).group(1).replace("<\\/", "</"))
    events = story["events"]
    assert [e["text"] for e in events] == ["put the cube on the table", "don't put it there"]
    assert [e["time"] for e in events] == [0.0, 2.5]
    assert events[0]["understood"] == "put the cube on the table" and "planned in" in events[0]["outcome"]
    assert [c["name"] for c in story["checks"]] == list(run.report["checks"])
    assert {"place", "avoid", "collision_free"} <= set(run.report["checks"])
