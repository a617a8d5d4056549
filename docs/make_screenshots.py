"""Writes docs/replay.png: the HTML replay in headless Chromium at three moments of the default
scenario and one moment of a conversation with a refused and a failed command.

    python docs/make_screenshots.py            # needs chromium + chromedriver and selenium

Each shot's caption text is read back and printed, so a wrong moment shows in the output.
"""

from __future__ import annotations

import io
import sys
import tempfile
from pathlib import Path

from PIL import Image

from dgg_drake import paths
from dgg_drake.replay_browser import caption_text, headless_chromium, open_replay, seek
from dgg_drake.scenario import LoadScenario
from dgg_drake.simulation import RunScenario

DOCS = Path(__file__).resolve().parent
SHOTS = (
    (paths.DEFAULT_SCENARIO, (1.5, 3.5, 12.0)),  # first command, the replan, the results
    (DOCS / "refused_command.yaml", (3.5,)),  # refused, plan failed, then picked
)
WIDTH, HEIGHT = 1280, 720
PLANNING_LATENCY = 0.3  # [s], fixed so the picture does not depend on how busy the machine is


def main(out: Path = DOCS / "replay.png") -> int:
    images = []
    with tempfile.TemporaryDirectory() as folder, headless_chromium(WIDTH, HEIGHT) as driver:
        for scenario_file, times in SHOTS:
            html = Path(folder) / f"{Path(scenario_file).stem}.html"
            RunScenario(LoadScenario(filename=scenario_file), html=html, planning_latency=PLANNING_LATENCY)
            open_replay(driver, html, times[0])
            for t in times:
                seek(driver, t)
                print(f"{Path(scenario_file).name} t = {t} s:\n  " + caption_text(driver).replace("\n", "\n  "))
                images.append(Image.open(io.BytesIO(driver.get_screenshot_as_png())).convert("RGB"))
    w, h = images[0].size
    sheet = Image.new("RGB", (2 * w, 2 * h), "white")
    for i, image in enumerate(images):
        sheet.paste(image, ((i % 2) * w, (i // 2) * h))
    sheet = sheet.resize((w, h), Image.LANCZOS)  # four shots in one 1280 x 720 picture
    temporary = out.with_suffix(".tmp.png")
    sheet.save(temporary)
    temporary.replace(out)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
