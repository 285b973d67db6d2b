"""``bench openvino-async`` runs the shipped IR both ways and prints one JSON object last."""

from __future__ import annotations

import importlib.util
import json

import pytest

from edge.cli import main


def test_prints_both_rates_and_their_ratio(capsys):
    if importlib.util.find_spec("openvino") is None:   # importing it here would start its telemetry
        pytest.skip("openvino is not installed (the appliance extra)")
    assert main(["bench", "openvino-async", "--frames", "2", "--rounds", "1", "--json"]) == 0
    out = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert out["sync_fps_median"] > 0 and out["async2_fps_median"] > 0
    assert out["async2_over_sync"] == pytest.approx(out["async2_fps_median"] / out["sync_fps_median"], rel=0.01)
