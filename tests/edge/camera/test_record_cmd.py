"""``tomato-edge record``: a file that plain pyrealsense2 plays back, aligned, frame by frame."""

from __future__ import annotations

import json

import numpy as np
import pytest

from edge.camera import EndOfRecording, open_camera
from edge.cli import main
from edge.config import load_config

rs = pytest.importorskip("pyrealsense2", reason="pyrealsense2 does not import here; it needs libusb-1.0 (apt-get install libusb-1.0-0)")

pytestmark = pytest.mark.timeout(90)

CONFIG = "camera:\n  width_px: 424\n  height_px: 240\n  fps: 30\n  seed: 3\n"


def plain_playback(path) -> list[tuple[int, int]]:
    """(colour, depth) frame numbers of each aligned frameset, with nothing of ours in between."""
    pipe, cfg = rs.pipeline(), rs.config()
    cfg.enable_device_from_file(str(path), repeat_playback=False)
    cfg.resolve(rs.pipeline_wrapper(pipe)).get_device().as_playback().set_real_time(False)
    pipe.start(cfg)
    align, out = rs.align(rs.stream.color), []
    try:
        while True:
            ok, fs = pipe.try_wait_for_frames(1000)
            if not ok:
                break
            a = align.process(fs)
            c, d = a.get_color_frame(), a.get_depth_frame()
            if c and d and np.asanyarray(d.get_data()).shape == (240, 424):
                out.append((c.get_frame_number(), d.get_frame_number()))
    finally:
        pipe.stop()
    return out


def test_record_synthetic_plays_back_in_plain_pyrealsense2(tmp_path, capsys):
    conf = tmp_path / "c.yaml"
    conf.write_text(CONFIG)
    out = tmp_path / "x.db3"
    assert main(["record", "--source", "synthetic", "--out", str(out), "--seconds", "1",
                 "--config", str(conf), "--bank", "2"]) == 0
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert summary == {"out": str(out), "source": "synthetic", "frames": 30, "fps": 30,
                       "bytes": out.stat().st_size}
    sets = plain_playback(out)
    assert len(sets) >= 30
    assert {c for c, _ in sets} == set(range(30))
    # And the appliance's own path reads it: playback from the config, to the end.
    cfg = load_config(conf).camera.model_copy(update={"source": "playback", "playback_path": str(out)})
    with open_camera(cfg) as cam:
        n = 0
        with pytest.raises(EndOfRecording):
            while True:
                cam.read(2.0)
                n += 1
    assert n == 30


@pytest.mark.parametrize(("argv", "match"), [
    # librealsense writes .db3 only
    (["--out", "x.bag", "--seconds", "1"], "writes .db3 recordings only"),
    # nothing to record
    (["--out", "x.db3", "--seconds", "0"], "must be positive"),
])
def test_bad_arguments_exit_with_a_reason(tmp_path, capsys, argv, match):
    argv = [a if not a.startswith("x.") else str(tmp_path / a) for a in argv]
    assert main(["record", "--source", "synthetic", *argv]) == 64   # EX_USAGE
    assert match in capsys.readouterr().err
    assert not list(tmp_path.iterdir())


def test_playback_is_not_a_source_to_record(tmp_path, capsys):
    conf = tmp_path / "c.yaml"
    conf.write_text("camera:\n  source: playback\n")
    assert main(["record", "--out", str(tmp_path / "x.db3"), "--seconds", "1", "--config", str(conf)]) == 64
    assert "give --source synthetic or realsense" in capsys.readouterr().err
