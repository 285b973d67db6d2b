"""tools/train_offline.sh end to end on the CPU: scenes rendered, a time-boxed run, its files in OUT."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("torch")
pytest.importorskip("ultralytics")

pytestmark = [pytest.mark.train, pytest.mark.slow]

SCRIPT = Path(__file__).resolve().parents[2] / "tools" / "train_offline.sh"


def _run(args, env_extra, cwd):
    env = {**os.environ, "PYTHON": sys.executable, **env_extra}
    return subprocess.run(["bash", str(SCRIPT), *args], capture_output=True, text=True, env=env, cwd=cwd,
                          timeout=600)


def test_a_time_boxed_run_leaves_its_weights_log_and_commands(tmp_path):
    settings = {"OUT": "out", "WORK": str(tmp_path / "work"), "SCENES": "20", "SEED": "7", "IMGSZ": "160",
                "BATCH": "4", "MINUTES": "0.2", "DEVICE": "cpu", "WORKERS": "1",
                "WHEEL_DIR": str(tmp_path / "no_wheels")}   # this environment's packages, whatever .whl holds
    done = _run(["train"], settings, cwd=tmp_path)   # OUT is relative to where it is given
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    out = tmp_path / "out"
    assert {p.name for p in out.iterdir()} == {"best.pt", "last.pt", "results.csv", "args.yaml", "train.log",
                                               "synth.log"}
    log = (out / "train.log").read_text().splitlines()
    assert log[0] == (f"tomato-edge synth --out {tmp_path}/work/data --count 20 --seed 7 --workers 1 "
                      "--condition default+training+training_row_behind")
    data = tmp_path / "work" / "data"
    assert log[1].startswith(f"tomato-edge model train --data {data}/data.yaml --arch fastmlca-n")
    assert "--init-weights models/stem_fastmlca_n.pt" in log[1] and "--hyp time=" in log[1]
    epochs = (out / "results.csv").read_text().strip().splitlines()[1:]
    assert len(epochs) >= 1
    import torch

    ckpt = torch.load(out / "best.pt", map_location="cpu", weights_only=False)
    assert ckpt["optimizer"] is None   # stripped: small enough to bring back
    assert ckpt["train_args"]["imgsz"] == 160 and ckpt["train_args"]["batch"] == 4

    # Back here: the same scenes rendered again from the log, the run exported, quantised, scored.
    done = _run(["evaluate"], {**settings, "EVAL_SCENES": "1", "CALIB": "8", "INPUT_HW": "160x320"}, cwd=tmp_path)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    again = sorted(p.name for p in (tmp_path / "work" / "data_again" / "images" / "train").iterdir())
    assert again == sorted(p.name for p in (tmp_path / "work" / "data" / "images" / "train").iterdir())
    scored = json.loads((out / "model_eval_conditions.json").read_text().strip().splitlines()[-1])
    assert scored["box_merge_iou"] == 0.6 and scored["scenes_per_condition"] == 1
    assert {r["condition"] for r in scored["conditions"]} >= {"default", "backlit", "row_behind", "stereo_depth"}
    assert scored["input_size"] == "320x160"
    for name, segmenter in (("eval_end_to_end_conditions.json", "stem map"),
                            ("eval_end_to_end_kmeans_conditions.json", "K-means")):
        e2e = json.loads((out / name).read_text().strip().splitlines()[-1])
        assert e2e["segmenter"] == segmenter and len(e2e["conditions"]) == len(scored["conditions"])
        assert e2e["detector"] in (str(p) for p in (out / "export").rglob("*") if p.suffix in (".xml", ".onnx"))


def test_no_command_or_an_unknown_one_is_a_usage_error(tmp_path):
    for args in ([], ["fit"]):
        done = _run(args, {}, cwd=tmp_path)
        assert done.returncode == 2 and "usage:" in done.stderr


def test_a_set_of_ones_own_is_trained_on_and_no_scenes_are_rendered(tmp_path, rectangles_dataset):
    data = rectangles_dataset(tmp_path / "mine", n_train=8, n_val=4, width=160, height=96)
    settings = {"OUT": str(tmp_path / "out"), "WORK": str(tmp_path / "work"), "DATA": str(data),
                "IMGSZ": "160", "BATCH": "4", "MINUTES": "0.1", "DEVICE": "cpu", "WORKERS": "1", "ARCH": "yolov8n",
                "WHEEL_DIR": str(tmp_path / "no_wheels")}
    done = _run(["train"], settings, cwd=tmp_path)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    log = (tmp_path / "out" / "train.log").read_text().splitlines()
    assert log[0] == f"# data: {data}"
    assert log[1].startswith(f"tomato-edge model train --data {data} --arch yolov8n")
    assert "--init-weights" not in log[1]   # the baseline starts from scratch
    assert not (tmp_path / "work" / "data").exists()
    assert (tmp_path / "out" / "best.pt").is_file()
