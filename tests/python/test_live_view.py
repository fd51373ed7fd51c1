# The live view of xpmarl-sumo --gui under Xvfb: 20 steps with screenshots; the frames exist, the map fills
# most of the frame, CAVs of different ranks have different colours, --realtime paces the steps, and
# evaluation/make_video.sh makes a video of the frames. Skips where no X server can be started.
import colorsys
import re
import shutil
import subprocess

import numpy as np
import pytest

XVFB = ["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24"]


@pytest.fixture(scope="module")
def xvfb():
    if shutil.which("xvfb-run") is None:
        pytest.skip("no X server: xvfb-run not found (Debian xvfb)")
    if subprocess.run(XVFB + ["true"], capture_output=True, timeout=60).returncode != 0:
        pytest.skip("no X server: xvfb-run could not start Xvfb")


def priority_color(position, agents):
    # controllers/live_view.cpp priorityColor: hue 0 (acts first) .. 240 degrees (acts last).
    return np.array(colorsys.hsv_to_rgb(240.0 * position / (agents - 1) / 360.0, 1.0, 1.0))


def test_gui_frames_show_the_map_and_the_ranks(xvfb, binary_dir, source_dir, tmp_path):
    import matplotlib.image
    frames = tmp_path / "frames"
    run = subprocess.run(XVFB + [str(binary_dir / "xpmarl-sumo"), "--scenario", "cpm_full", "--gui", "--realtime",
                                 "--steps", "20", "--screenshot-dir", str(frames), "--quiet"],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    # --realtime: 20 steps of at least 50 ms.
    assert float(re.search(r"([0-9.]+) s wall", run.stdout).group(1)) >= 0.95
    pngs = sorted(frames.glob("frame_*.png"))
    assert len(pngs) >= 18, [p.name for p in pngs]  # sumo-gui writes a frame after drawing the next step
    image = matplotlib.image.imread(str(pngs[-1]))[:, :, :3]
    height, width, _ = image.shape
    background = image[2, 2]
    drawn = np.abs(image - background).sum(axis=2) > 0.05
    rows, cols = np.where(drawn)
    covered_h = (rows.max() - rows.min() + 1) / height
    covered_w = (cols.max() - cols.min() + 1) / width
    assert max(covered_h, covered_w) > 0.85 and covered_h * covered_w > 0.5, (covered_h, covered_w)
    agents = 15
    seen = []
    for position in range(agents):
        near = np.abs(image - priority_color(position, agents)).max(axis=2) < 0.06
        if near.sum() >= 20:
            seen.append(position)
    assert len(seen) >= 8, seen  # most ranks visible, each in its own colour
    # A video of the frames (Debian ffmpeg), where ffmpeg is installed.
    if shutil.which("ffmpeg"):
        out = tmp_path / "run.mp4"
        subprocess.run([str(source_dir / "evaluation/make_video.sh"), str(frames), str(out)], check=True)
        assert out.stat().st_size > 1000


def test_python_render_mode_human_runs_the_live_view(xvfb, binary_dir):
    script = """
import numpy as np, xpmarl_sumo as xs
with xs.parallel_env(scenario="cpm_intersection", model="m1", seed=0, render_mode="human") as env:
    assert env.render_mode == "human"
    controller = xs.load_controller("m1")
    env.reset()
    for _ in range(5):
        env.step(controller.act(env))
        assert env.render() is None
print("ok")
"""
    import os
    import sys
    run = subprocess.run(XVFB + [sys.executable, "-c", script], capture_output=True, text=True, timeout=300,
                         env=dict(os.environ, PYTHONPATH=str(binary_dir / "python")))
    # libtraci prints its connection retries on stdout.
    assert run.returncode == 0 and run.stdout.strip().splitlines()[-1] == "ok", run.stdout + run.stderr
