"""The replay tells the story, read in headless Chromium: the caption, the results card, the paths
and markers at given times, and Meshcat's own time control in step with `#t=`."""

import contextlib
import io
import json

import pytest

from dgg_drake import cli, paths
from dgg_drake.replay_browser import (
    caption_text,
    find_browser,
    headless_chromium,
    open_replay,
    results_text,
    seek,
)

pytestmark = pytest.mark.skipif(find_browser() is None, reason="needs chromium and chromedriver")
REFUSED_SCENARIO = paths.REPO_DIR / "docs" / "refused_command.yaml"


def simulate(tmp_path_factory, *scenario):
    out = tmp_path_factory.mktemp("replay")
    html, report = out / "replay.html", out / "report.json"
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        assert (
            cli.main(["simulate", *scenario, "--html", str(html), "--report", str(report), "--planning-latency", "0.3"])
            == 0
        )  # fixed: the run does not depend on the load
    return html, json.loads(report.read_text())


@pytest.fixture(scope="module")
def default_run(tmp_path_factory):
    return simulate(tmp_path_factory, "--duration", "4.5")  # both commands and their plans


@pytest.fixture(scope="module")
def refused_run(tmp_path_factory):
    return simulate(tmp_path_factory, str(REFUSED_SCENARIO), "--duration", "3.5")


@pytest.fixture(scope="module")
def browser():
    with headless_chromium(width=800, height=450) as driver:
        yield driver


@pytest.fixture(scope="module")
def default_page(default_run, browser):
    """The default run's replay, loaded once; each test seeks in it."""
    open_replay(browser, default_run[0], 0.0)
    return browser, default_run[1]


def look(driver, path):
    """{visible, opacity, count (points drawn)} of a drawn path or marker, as the page set it."""
    return driver.execute_script("return window.dggLook(arguments[0]);", path)


def test_the_caption_says_what_was_said_understood_and_what_became_of_it(default_page):
    browser, report = default_page
    seek(browser, 1.5)
    text = caption_text(browser)
    assert "0.0 s: “put the cube on the table”" in text
    assert "understood as: put the cube on the table" in text and "planned in" in text
    assert "don't put it there" not in text  # not said yet
    assert results_text(browser) == ""  # the results card comes at the end
    seek(browser, 4.0)
    text = caption_text(browser)
    assert "2.5 s: “don't put it there”" in text and "understood as: don't put the cube there" in text
    assert report["events"][1]["outcome_words"] in text


def test_meshcat_time_control_shows_the_time_of_the_url(default_page):
    browser, _ = default_page
    seek(browser, 3.25)
    assert browser.execute_script("return viewer.animator.time_scrubber.getValue()") == pytest.approx(3.25)
    assert browser.execute_script("return viewer.animator.playing") is False


def test_paths_appear_with_their_plan_and_fade_when_replaced(default_page):
    browser, _ = default_page
    seek(browser, 1.5)
    first, second = look(browser, "/dgg/plans/plan_1/planned"), look(browser, "/dgg/plans/plan_2/planned")
    assert first["visible"] and not second["visible"] and first["opacity"] == pytest.approx(0.45)
    early = look(browser, "/dgg/plans/plan_1/travelled")
    assert early["visible"] and early["opacity"] == 1.0 and early["count"] > 0
    seek(browser, 4.0)
    first, second = look(browser, "/dgg/plans/plan_1/planned"), look(browser, "/dgg/plans/plan_2/planned")
    assert first["opacity"] == pytest.approx(0.15) and second["visible"]  # plan 1 was replaced at 2.5 s
    late = look(browser, "/dgg/plans/plan_1/travelled")
    assert late["count"] > early["count"] and late["opacity"] < 1.0


def test_markers_show_while_in_force_and_have_a_legend(default_page):
    browser, _ = default_page
    story = browser.execute_script("return window.dggStory")
    repulsion = [m for m in story["markers"] if m["kind"] == "repulsion"]
    assert repulsion and min(m["start"] for m in repulsion) >= 2.5  # made by "don't put it there"
    seek(browser, 1.5)
    assert not any(x["visible"] for x in look(browser, [m["path"] for m in repulsion]))
    seek(browser, 4.0)
    in_force = [m["start"] <= 4.0 and (m["end"] is None or 4.0 < m["end"]) for m in story["markers"]]
    assert [x["visible"] for x in look(browser, [m["path"] for m in story["markers"]])] == in_force
    assert any(in_force)
    legend = browser.find_element("id", "dgg-legend").text
    assert "kept away from" in legend and "target of the hand" in legend


def test_the_results_card_lists_every_check_at_the_end(default_page):
    browser, report = default_page
    seek(browser, report["sim_time_s"])
    card = results_text(browser)
    assert card.startswith("Results: ")
    for name, check in report["checks"].items():  # 4.5 s in, the cube is not down yet: some fail
        assert f"{name} {'passed' if check['ok'] else 'FAILED'}" in card
    assert "place FAILED" in card and "collision_free passed" in card


def test_a_refused_and_a_failed_command_are_told_as_such(refused_run, browser):
    html, report = refused_run
    open_replay(browser, html, 2.0)
    text = caption_text(browser)
    # Nothing is held and nothing was said before: "it" has no referent, and the grounding says so
    # (with the calibration refitted in the fifteenth session, p = 0.57; before, the mapper refused
    # it: "nothing to put down").
    assert "“put it on the table”" in text and "understood as: not understood" in text
    assert "“pick up the blue block”" in text and "→ plan failed: target" in text and "out of reach" in text
    seek(browser, report["sim_time_s"])
    assert "pick FAILED" in results_text(browser)  # 3.5 s in, the red block is not grasped yet
