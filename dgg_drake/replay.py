"""Self-contained HTML replays: the Meshcat recording plus the language, as it is spoken.

`meshcat.StaticHtml()` after a recording is a single HTML file that needs no network. To it we add
the end effector's path (a line in the scene), markers for the targets and repulsion sources the
robot was given (shown while they are in force), and a caption overlay that shows each language
event from its time on, with what the robot understood. The page starts playing by itself; a URL
suffix `#t=4.5` opens it paused at 4.5 s (handy for screenshots).
"""

from __future__ import annotations

import html
import json
from pathlib import Path

import numpy as np
from pydrake.geometry import Meshcat, Rgba, Sphere
from pydrake.math import RigidTransform

CAMERA_POSITION = np.array([2.3, -1.7, 1.9])  # where the replay's camera starts [m]
CAMERA_TARGET = np.array([0.6, 0.0, 0.7])  # what it looks at [m]

_OVERLAY = """
<div id="dgg-caption" style="position: fixed; left: 12px; bottom: 12px; max-width: 60%;
  font: 15px/1.4 sans-serif; color: #fff; background: rgba(20, 20, 30, 0.78); padding: 10px 14px;
  border-radius: 6px; pointer-events: none;">
  <div id="dgg-title" style="font-weight: bold; margin-bottom: 4px;"></div>
  <div id="dgg-lines"></div>
</div>
<script>
(function () {
  const scenario = __SCENARIO__;
  const events = __EVENTS__;
  function escape(text) {
    const div = document.createElement("div");
    div.textContent = text;
    return div.innerHTML;
  }
  function show(time) {
    document.getElementById("dgg-title").textContent =
      scenario + "   t = " + time.toFixed(2) + " s";
    const lines = [];
    for (const e of events) {
      if (e.time > time + 1e-9) break;
      const recent = time - e.time < 2.0;
      lines.push('<div style="opacity: ' + (recent ? 1.0 : 0.6) + '">' + e.time.toFixed(1) +
        ' s: &ldquo;' + escape(e.text) + '&rdquo;' +
        (e.understood ? ' <span style="color: #9fe">&rarr; ' + escape(e.understood) + '</span>' : '') +
        '</div>');
    }
    document.getElementById("dgg-lines").innerHTML = lines.join("") || "(no command yet)";
  }
  function tick() {
    const animator = (typeof viewer !== "undefined") ? viewer.animator : null;
    show(animator ? animator.time : 0.0);
    requestAnimationFrame(tick);
  }
  window.addEventListener("load", function () {
    setTimeout(function () {
      const match = window.location.hash.match(/t=([0-9.]+)/);
      if (typeof viewer !== "undefined") {
        if (match) {
          const t = parseFloat(match[1]);
          viewer.animator.pause();
          viewer.animator.seek(t);
          viewer.animator.time = t;
        } else if (!viewer.animator.playing) {
          viewer.animator.play();
        }
      }
      tick();
    }, 300);
  });
})();
</script>
"""


def add_path_and_markers(meshcat: Meshcat, ee_positions: np.ndarray, markers=()) -> None:
    """Draws the end effector's path and the given markers in `meshcat` (before StaticHtml()).

    Args:
        meshcat: The Meshcat the run was recorded in.
        ee_positions: (N, 3) gripper positions along the run [m].
        markers: (name, position (3,), rgba tuple) triples, e.g. targets and repulsion sources.
    """
    if len(ee_positions) >= 2:
        meshcat.SetLine("/dgg/end_effector_path", np.asarray(ee_positions, dtype=float).T, 2.0,
                        Rgba(1.0, 0.55, 0.0, 1.0))
    for name, position, rgba in markers:
        path = f"/dgg/markers/{name}"
        meshcat.SetObject(path, Sphere(0.02), Rgba(*rgba))
        meshcat.SetTransform(path, RigidTransform(np.asarray(position, dtype=float)))


def write_replay_html(meshcat: Meshcat, filename: str | Path, scenario_name: str,
                      events: list[dict]) -> None:
    """Writes meshcat.StaticHtml() with the caption overlay.

    Args:
        meshcat: The Meshcat holding the published recording.
        filename: Output HTML file.
        scenario_name: Shown in the caption's title.
        events: dicts with `time` [s], `text` and optionally `understood` (a short summary).
    """
    meshcat.SetCameraPose(CAMERA_POSITION, CAMERA_TARGET)
    page = meshcat.StaticHtml()
    captions = [
        {"time": float(e["time"]), "text": str(e["text"]), "understood": str(e.get("understood") or "")}
        for e in events
    ]
    overlay = _OVERLAY.replace("__SCENARIO__", json.dumps(html.escape(scenario_name))).replace(
        "__EVENTS__", json.dumps(captions).replace("</", "<\\/")
    )
    closing = page.rfind("</body>")
    if closing < 0:
        raise RuntimeError("meshcat.StaticHtml() returned a page without </body>")
    Path(filename).write_text(page[:closing] + overlay + page[closing:], encoding="utf-8")
