"""The replay's overlay: HTML and JavaScript added to meshcat.StaticHtml() (see replay.py).

`__STORY__` is replaced by the JSON of the story (replay.write_replay_html). The script reads
Meshcat's animation time every frame and shows the captions said so far, the paths and markers in
force, the 3D labels and, at the end, the results card. `#t=4.5` in the URL opens the page paused
at 4.5 s, with Meshcat's own time control showing the same time.
"""

OVERLAY = r"""
<style>
  .dgg-box { position: fixed; font: 14px/1.35 sans-serif; color: #fff; background: rgba(20, 22, 32, 0.82);
             padding: 9px 13px; border-radius: 6px; pointer-events: none; }
  #dgg-caption { left: 12px; bottom: 12px; max-width: 58%; }
  #dgg-title { font-weight: bold; margin-bottom: 5px; }
  .dgg-event { margin-top: 4px; padding-left: 9px; border-left: 5px solid #777; }
  .dgg-event.dgg-old { opacity: 0.55; font-size: 12px; }
  .dgg-understood { color: #aee8ff; }
  .dgg-outcome { color: #d8ffd0; }
  .dgg-outcome.dgg-bad { color: #ffb3a8; }
  #dgg-legend { left: 12px; top: 12px; font-size: 12px; }
  .dgg-swatch { display: inline-block; width: 11px; height: 11px; border-radius: 6px; margin-right: 5px;
                vertical-align: -1px; }
  #dgg-results { right: 12px; bottom: 12px; max-width: 55%; max-height: calc(100% - 24px); overflow-y: auto;
                 display: none; }
  #dgg-results table { border-collapse: collapse; font-size: 13px; }
  #dgg-results td { padding: 2px 8px 2px 0; vertical-align: top; }
  .dgg-passed { color: #8f8; } .dgg-FAILED { color: #f88; } .dgg-not-tested { color: #fd6; }
  .dgg-label { position: fixed; font: 12px sans-serif; color: #111; background: rgba(255, 255, 255, 0.75);
               padding: 1px 4px; border-radius: 3px; pointer-events: none; transform: translate(-50%, -50%);
               white-space: nowrap; }
</style>
<div id="dgg-legend" class="dgg-box"></div>
<div id="dgg-caption" class="dgg-box"><div id="dgg-title"></div><div id="dgg-lines"></div></div>
<div id="dgg-results" class="dgg-box"></div>
<div id="dgg-labels"></div>
<script>
(function () {
  const story = __STORY__;
  window.dggStory = story;
  function escape(text) {
    const div = document.createElement("div");
    div.textContent = text;
    return div.innerHTML;
  }
  function node(path) {
    if (typeof viewer === "undefined") return null;
    return viewer.scene_tree.find(path.split("/").filter(Boolean));
  }
  function eachMaterial(object, fn) {
    object.traverse(function (o) { if (o.material) fn(o.material, o); });
  }
  function setLook(path, visible, opacity, count) {
    const n = node(path);
    if (!n || !n.object) return;
    n.object.visible = visible;
    eachMaterial(n.object, function (material, o) {
      material.transparent = opacity < 1.0;
      material.opacity = opacity;
      if (count !== undefined && o.geometry) o.geometry.setDrawRange(0, count);
    });
  }
  function bad(outcome) {
    return /^(refused|plan failed|not understood|not grounded|ambiguous)/.test(outcome);
  }
  // The legend: what the colours and markers mean.
  (function legend() {
    const rows = ['<b>Paths</b> (one colour per command): thin = as planned, thick = travelled, faded = replaced'];
    for (const m of story.legend) {
      rows.push('<span class="dgg-swatch" style="background:' + m.color + '"></span>' + escape(m.label));
    }
    rows.push('Frames: <span style="color:#f66">x</span> <span style="color:#6d6">y</span> ' +
              '<span style="color:#69f">z</span>; &ldquo;me&rdquo; is the robot, &ldquo;you&rdquo; the speaker');
    document.getElementById("dgg-legend").innerHTML = rows.join("<br>");
  })();
  (function results() {
    const rows = ['<div style="font-weight:bold;margin-bottom:4px">Results: ' + escape(story.verdict) + '</div>',
                  '<table>'];
    for (const c of story.checks) {
      rows.push('<tr><td>' + escape(c.name) + '</td><td class="dgg-' + c.status.replace(" ", "-") + '">' +
                escape(c.status) + '</td><td>' + escape(c.details) + '</td></tr>');
    }
    rows.push('</table>');
    if (!story.checks.length) rows.push("no checks: the scenario's expect is empty");
    document.getElementById("dgg-results").innerHTML = rows.join("");
  })();
  const labels = story.labels.map(function (label) {
    const div = document.createElement("div");
    div.className = "dgg-label";
    div.textContent = label.text;
    document.getElementById("dgg-labels").appendChild(div);
    return div;
  });
  function showCaptions(time) {
    document.getElementById("dgg-title").textContent = story.scenario + "   t = " + time.toFixed(2) + " s";
    const said = story.events.filter(function (e) { return e.time <= time + 1e-9; });
    const lines = said.map(function (e, i) {
      const latest = i === said.length - 1;
      return '<div class="dgg-event' + (latest ? '' : ' dgg-old') + '" style="border-color:' + e.color + '">' +
        e.time.toFixed(1) + ' s: &ldquo;' + escape(e.text) + '&rdquo;' +
        '<br><span class="dgg-understood">understood as: ' + escape(e.understood || "-") + '</span>' +
        '<br><span class="dgg-outcome' + (bad(e.outcome) ? ' dgg-bad' : '') + '">&rarr; ' +
        escape(e.outcome) + '</span></div>';
    });
    document.getElementById("dgg-lines").innerHTML = lines.join("") || "(nothing said yet)";
    const end = story.duration - 0.05;
    document.getElementById("dgg-results").style.display = time >= end ? "block" : "none";
  }
  function showScene(time) {
    for (const plan of story.plans) {
      const shown = time >= plan.start - 1e-9;
      const replaced = plan.replaced !== null && time >= plan.replaced - 1e-9;
      let count = 0;
      while (count < plan.times.length && plan.times[count] <= time + 1e-9) count++;
      setLook(plan.planned, shown, replaced ? 0.15 : 0.45);
      setLook(plan.travelled, shown && count > 0, replaced ? 0.3 : 1.0, count);
    }
    for (const m of story.markers) {
      const inForce = time >= m.start - 1e-9 && (m.end === null || time < m.end - 1e-9);
      setLook(m.path, inForce, m.kind === "slow_zone" ? 0.12 : 0.85);
    }
  }
  function showLabels() {
    if (typeof viewer === "undefined" || !viewer.camera) return;
    const canvas = viewer.renderer.domElement.getBoundingClientRect();
    story.labels.forEach(function (label, i) {
      // World z-up to the viewer's y-up scene (Meshcat rotates its scene by -90 deg about x).
      const p = viewer.camera.position.clone();
      p.set(label.position[0], label.position[2], -label.position[1]);
      p.project(viewer.camera);
      const visible = p.z < 1;
      labels[i].style.display = visible ? "block" : "none";
      labels[i].style.left = (canvas.left + (p.x + 1) / 2 * canvas.width) + "px";
      labels[i].style.top = (canvas.top + (1 - p.y) / 2 * canvas.height) + "px";
    });
  }
  function currentTime() {
    return (typeof viewer !== "undefined") ? viewer.animator.time : 0.0;
  }
  // How a drawn path or marker looks now (for tests): visible, opacity, points drawn.
  window.dggLook = function (path) {
    if (Array.isArray(path)) return path.map(window.dggLook);
    const n = node(path);
    const look = {visible: n.object.visible};
    eachMaterial(n.object, function (material, o) {
      look.opacity = material.opacity;
      if (o.geometry) look.count = o.geometry.drawRange.count;
    });
    return look;
  };
  let wasPlaying = false, lastTime = 0.0, shown = null;
  function tick() {
    if (typeof viewer !== "undefined") {
      const animator = viewer.animator;
      // At the end Meshcat resets its clip to 0; keep the last frame (and the results) instead.
      if (wasPlaying && !animator.playing && lastTime > story.duration - 0.3) seekTo(story.duration);
      wasPlaying = animator.playing;
      lastTime = animator.time;
    }
    const time = currentTime();
    if (time !== shown) {  // redraw only when the time moved (software WebGL is slow)
      shown = time;
      showCaptions(time);
      showScene(time);
      if (typeof viewer !== "undefined") viewer.set_dirty();
    }
    showLabels();
    requestAnimationFrame(tick);
  }
  function seekTo(t) {
    const animator = viewer.animator;
    animator.pause();
    animator.seek(t);
    animator.display_progress(t);  // Meshcat's own time control shows the same time
  }
  function fromHash() {
    const match = window.location.hash.match(/t=([0-9.]+)/);
    if (match && typeof viewer !== "undefined") seekTo(parseFloat(match[1]));
    return match;
  }
  window.addEventListener("hashchange", fromHash);
  window.addEventListener("load", function () {
    setTimeout(function () {
      if (!fromHash() && typeof viewer !== "undefined" && !viewer.animator.playing) viewer.animator.play();
      tick();
    }, 300);
  });
})();
</script>
"""
