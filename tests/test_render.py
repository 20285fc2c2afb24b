"""Off-screen renders (dragon_mj.render), on the CPU renderer where there is no GPU.

MuJoCo picks its GL backend when it is first imported, and this test process
has imported it already (conftest), so everything that renders runs in a
subprocess, as a user would run it.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from dragon_mj import render

REPO = Path(__file__).resolve().parents[1]
SUBPROCESS_TIMEOUT_S = 300


def _env() -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(REPO), env.get("PYTHONPATH")]))
    return env


def run_render(*args: str, env: dict | None = None) -> subprocess.CompletedProcess:
    """``python -m dragon_mj.render ARGS`` from the repository root."""
    return subprocess.run([sys.executable, "-m", "dragon_mj.render", "--no-progress", *args], cwd=REPO,
                          env=env or _env(), capture_output=True, text=True, timeout=SUBPROCESS_TIMEOUT_S)


def run_python(code: str) -> dict:
    """Run ``code`` in a fresh interpreter; it prints one JSON object as its last line."""
    done = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], cwd=REPO, env=_env(),
                          capture_output=True, text=True, timeout=SUBPROCESS_TIMEOUT_S)
    assert done.returncode == 0, done.stderr[-3000:]
    return json.loads(done.stdout.strip().splitlines()[-1])


def read_video(path: Path) -> np.ndarray:
    import imageio.v3 as iio

    return np.asarray(iio.imread(path))


# ---------------------------------------------------------------------------
# Pure parts: no GL


def test_frame_times_follow_start_plus_k_speedup_over_fps():
    times = render.frame_times(100.0, 103.0, 10.0, 1.0)
    assert len(times) == 30
    np.testing.assert_allclose(times, 100.0 + 0.1 * np.arange(30))
    assert len(render.frame_times(0.0, 412.473838, 30.0, 10.0)) == math.ceil(412.473838 / (10 / 30))


def test_frame_times_insert_the_first_contact_once():
    times = render.frame_times(0.0, 10.0, 1.0, 1.0, extra_s=(10.0, 3.0, 20.0))
    np.testing.assert_allclose(times, list(range(10)) + [10.0])  # 3.0 is a frame already, 20.0 outside


def test_frame_times_reject_empty_range():
    with pytest.raises(render.RenderError, match="--end"):
        render.frame_times(5.0, 5.0, 10.0, 1.0)


def test_colour_map_is_neutral_at_the_head_speed_and_diverges():
    ratios = np.array([0.0, 0.9, 0.99, 1.0, 1.01, 1.1, 2.0])
    t = render.speed_ratio_to_unit(ratios)
    assert t[3] == 0.0 and t[0] == -1.0 and t[-1] == 1.0
    assert np.all(np.diff(t) > 0)
    np.testing.assert_allclose(render.unit_to_speed_ratio(t), ratios, atol=1e-12)
    rgba = render.speed_colors(ratios)
    assert rgba.shape == (7, 4)
    assert rgba[0, 2] > rgba[0, 0]  # slower: blue
    assert rgba[-1, 0] > rgba[-1, 2]  # faster: red
    np.testing.assert_allclose(rgba[3, :3], render.SPEED_COLOR_STOPS[2][1])


def test_bench_speed_is_the_mean_of_its_handles_over_the_head():
    speeds = np.array([[2.0, 1.0], [1.0, 1.0], [3.0, 0.5]])
    np.testing.assert_allclose(render.bench_speed_ratios(speeds), [[0.75, 1.0], [1.0, 0.75]])


def test_default_clips_cover_both_scenes_and_hold_the_first_contact(tmp_path):
    specs = render.default_clip_specs(tmp_path)
    assert [(s.scene, s.camera) for s in specs] == [("coil", "top"), ("turn", "top")]
    assert specs[0].start_s is None and specs[0].end_s is None  # 0 s .. termination
    assert specs[0].hold_s > 0 and specs[1].hold_s == 0
    assert all(s.out_path().parent == tmp_path for s in specs)


def test_clip_argv_round_trips_through_the_parser(tmp_path):
    spec = render.ClipSpec(scene="turn", start_s=-5.0, end_s=5.0, fps=12.0, speedup=2.5, width=320, height=180,
                           camera="chase", out=tmp_path / "a.mp4", hold_s=1.0)
    scenario = render.Scenario(pitch_m=0.6, turn_pitch_m=1.8)
    args = render.build_parser().parse_args(render.clip_argv(spec, None, scenario))
    assert (args.scene, args.start, args.end, args.fps, args.speedup, args.width, args.height, args.camera,
            args.out, args.hold) == ("turn", -5.0, 5.0, 12.0, 2.5, 320, 180, "chase", tmp_path / "a.mp4", 1.0)
    assert (args.pitch_m, args.turn_pitch_m) == (0.6, 1.8)


def test_gl_error_names_the_missing_packages(monkeypatch):
    monkeypatch.setattr(render.gl, "_GL_CHOSEN", None)
    monkeypatch.setattr(render.gl, "probe_gl", lambda backend: (False, f"{backend} cannot start"))
    monkeypatch.setattr(render.gl, "missing_gl_packages", lambda: ["libegl-mesa0", "libosmesa6"])
    monkeypatch.setenv("MUJOCO_GL", "egl")
    with pytest.raises(render.GLUnavailable) as err:
        render.choose_gl()
    message = str(err.value)
    assert "\n" not in message
    assert "libegl-mesa0 libosmesa6" in message and "install-system-deps.sh" in message


# ---------------------------------------------------------------------------
# Command line: bad input


@pytest.mark.parametrize("args, words", [
    (["--fps", "0"], "--fps"),
    (["--fps", "-3"], "--fps"),
    (["--speedup", "nan"], "--speedup"),
    (["--start", "101", "--end", "100"], "--end"),
    (["--camera", "side"], "side"),
    (["--scene", "dance"], "dance"),
    (["--width", "161"], "--width"),
    (["--height", "0"], "--height"),
    (["--fps", "ten"], "ten"),
    (["--out", "clip.avi"], ".mp4"),
    (["--model", "no/such/model.xml"], "no/such/model.xml"),
    (["--pitch", "-1"], "--pitch"),
])
def test_bad_input_is_one_line_exit_2_and_no_file(tmp_path, args, words):
    out = tmp_path / "clip.mp4"
    argv = ["--start", "100", "--end", "101", "--width", "160", "--height", "90", "--out", str(out)] + args
    done = run_render(*argv)
    assert done.returncode == 2, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error:") and words in lines[0], done.stderr
    assert "Traceback" not in done.stderr
    assert list(tmp_path.iterdir()) == []  # no MP4, no temporary file


def test_no_backend_is_one_line_exit_1(tmp_path):
    done = run_render("--start", "100", "--end", "101", "--out", str(tmp_path / "c.mp4"),
                      env=dict(_env(), MUJOCO_GL="no-such-backend"))
    assert done.returncode == 1, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "no off-screen OpenGL" in lines[0], done.stderr
    assert list(tmp_path.iterdir()) == []


# ---------------------------------------------------------------------------
# Rendering


@pytest.fixture(scope="module")
def short_clip(tmp_path_factory) -> tuple[Path, subprocess.CompletedProcess]:
    out = tmp_path_factory.mktemp("clip") / "clip.mp4"
    done = run_render("--scene", "coil", "--start", "100", "--end", "101", "--fps", "10", "--speedup", "1",
                      "--width", "160", "--height", "90", "--out", str(out))
    assert done.returncode == 0, done.stderr
    return out, done


def test_short_clip_decodes_to_the_expected_frames(short_clip):
    out, done = short_clip
    frames = read_video(out)
    assert frames.shape == (10, 90, 160, 3)
    assert "frames/s" in done.stdout and "render: OpenGL through" in done.stderr
    assert [p.name for p in out.parent.iterdir()] == ["clip.mp4"]  # the temporary file was renamed


def test_short_clip_is_not_blank_and_moves(short_clip):
    frames = read_video(short_clip[0]).astype(float)
    for frame in frames:
        assert frame.std() > 10.0  # floor, benches, text: not one flat colour
        assert frame.max() - frame.min() > 100.0
    # The benches move: the picture changes between the first and the last frame
    # (away from the caption, whose digits change too).
    body = frames[:, 20:, :120]
    assert np.abs(body[-1] - body[0]).mean() > 0.3
    assert np.abs(body[1] - body[0]).mean() > 0.0


def test_dragon_is_where_the_kinematics_puts_it():
    """Project every bench centre and the head's front handle into a segmentation image of the top camera."""
    result = run_python("""
        import json
        import numpy as np
        from dragon_mj import render
        clip = render.prepare_clip(render.ClipSpec(scene="coil", start_s=100.0, end_s=100.5, fps=2, speedup=1,
                                                   width=640, height=360))
        import mujoco
        model, data = clip.model, clip.sim.data
        clip.pose(0)
        with mujoco.Renderer(model, 360, 640) as renderer:
            renderer.enable_segmentation_rendering()
            renderer.update_scene(data, camera="top", scene_option=clip.scene_option())
            seg = renderer.render()
        names = clip.sim.geometry.names
        look = np.array([model.geom(n + "_look").id for n in names])
        centres = data.geom_xpos[look]
        px = np.rint(render.project(model, data, "top", centres, 640, 360)).astype(int)
        inside = (px[:, 0] >= 0) & (px[:, 0] < 640) & (px[:, 1] >= 0) & (px[:, 1] < 360)
        hit = [int(seg[r, c, 0]) for c, r in px[inside]]
        body_of = [int(model.geom_bodyid[g]) if g >= 0 else -1 for g in hit]
        expected = [int(model.geom_bodyid[g]) for g in look[inside]]
        head_xy = clip._stager.state.xy_m[0, 0]
        head_px = np.rint(render.project(model, data, "top", [[*head_xy, centres[0, 2]]], 640, 360)[0]).astype(int)
        head_geom = int(seg[head_px[1], head_px[0], 0])
        print(json.dumps({"inside": int(inside.sum()), "benches": len(names),
                          "matches": int(sum(a == b for a, b in zip(body_of, expected))),
                          "head_geom": model.geom(head_geom).name if head_geom >= 0 else None,
                          "seg_type_geom": int(mujoco.mjtObj.mjOBJ_GEOM)}))
    """)
    assert result["inside"] == result["benches"]  # the top camera frames the whole dragon
    assert result["matches"] >= 0.98 * result["benches"], result
    assert result["head_geom"] in ("head_look", "head_front_handle"), result


def test_first_contact_is_highlighted_in_green(tmp_path):
    """With a first contact inside the clip, its frame is added and the pair is drawn green."""
    result = run_python(f"""
        import json
        from pathlib import Path
        import numpy as np
        from dragon_mj import render
        render.clip.find_first_contact = lambda model_path, scenario: render.Termination(101.25, (1, 9), None)
        clip = render.prepare_clip(render.ClipSpec(scene="coil", start_s=100.0, end_s=102.0, fps=2, speedup=1,
                                                   width=320, height=180))
        import mujoco
        with mujoco.Renderer(clip.model, 180, 320) as renderer:
            before, _ = clip.frame(renderer, 0)
            k = int(np.argmin(np.abs(clip.times_s - 101.25)))
            after, _ = clip.frame(renderer, k)
            rgba = clip.model.geom_rgba[[clip.model.geom("head_look").id, clip.model.geom("body_008_look").id]]
        def green(img):  # below the caption lines
            img = img[50:].astype(int)
            return int(((img[..., 1] > 200) & (img[..., 0] < 150) & (img[..., 2] < 150)).sum())
        print(json.dumps({{"times": clip.times_s.tolist(), "before": green(before), "after": green(after),
                          "rgba": rgba.tolist()}}))
    """)
    assert result["times"] == [100.0, 100.5, 101.0, 101.25, 101.5]
    assert result["before"] == 0 and result["after"] > 20, result
    np.testing.assert_allclose(result["rgba"], [render.COLLISION_RGBA] * 2, atol=1e-6)  # float32 in MuJoCo


def test_turn_scene_renders(tmp_path):
    out = tmp_path / "turn.mp4"
    done = run_render("--scene", "turn", "--start", "-1", "--end", "1", "--fps", "1", "--speedup", "1",
                      "--width", "160", "--height", "90", "--camera", "chase", "--out", str(out))
    assert done.returncode == 0, done.stderr
    assert read_video(out).shape == (2, 90, 160, 3)


def test_default_clips_render_both_scenes(tmp_path):
    """The batch command's entry point: each default clip renders and decodes."""
    written = render.default_clips(out_dir=tmp_path, progress=False, fps=1.0, speedup=100.0, width=160, height=90)
    expected = render.SCENES
    assert [p.name for p in written] == [f"{scene}_top.mp4" for scene in expected]
    for path in written:
        frames = read_video(path)
        assert frames.shape[1:] == (90, 160, 3) and len(frames) >= 2


def test_the_stage_takes_any_dragon_model(tmp_path):
    """A 40-bench dragon with shorter boards renders on the same stage, every bench in the top view."""
    from dragon_mj.model import DragonDesign, generate

    model = generate(DragonDesign(benches=40, body_length_m=1.5), tmp_path / "small_dragon.xml")
    out = tmp_path / "small.mp4"
    done = run_render("--model", str(model), "--start", "200", "--end", "201", "--fps", "2", "--speedup", "1",
                      "--width", "160", "--height", "90", "--out", str(out))
    assert done.returncode == 0, done.stderr
    frames = read_video(out)
    assert frames.shape == (2, 90, 160, 3) and frames[0].std() > 10.0
