"""LinkConfig: defaults, descriptions, and clear refusals."""

from __future__ import annotations

import pytest
from pydantic import ValidationError

from firmware_link.settings import LinkConfig


def test_defaults_open_nothing_and_every_field_is_described() -> None:
    cfg = LinkConfig()
    assert cfg.protocol == "none"
    for name, field in LinkConfig.model_fields.items():
        assert field.description, f"{name} has no description"
        assert not field.is_required(), f"{name} has no default"


def test_round_trips_through_a_dict() -> None:
    cfg = LinkConfig(protocol="modbus", port="/dev/tomato-arm", parity="E", unit_id=17)
    assert LinkConfig.model_validate(cfg.model_dump()) == cfg


@pytest.mark.parametrize(
    ("values", "field"),
    [
        ({"protocol": "framd"}, "protocol"),  # a typo names the field
        ({"bogus": 1}, "bogus"),  # unknown keys are refused, not ignored
        ({"parity": "X"}, "parity"),
        ({"stopbits": 3}, "stopbits"),
        ({"unit_id": 0}, "unit_id"),  # 0 is the broadcast address
        ({"unit_id": 248}, "unit_id"),  # 248..255 are reserved
        ({"baud": 0}, "baud"),
        ({"queue_depth": 0}, "queue_depth"),
        ({"port": ""}, "port"),
        ({"heartbeat_period_s": 0.5, "link_down_timeout_s": 0.6}, "link_down_timeout_s"),
        ({"reconnect_backoff_min_s": 2, "reconnect_backoff_max_s": 1}, "reconnect_backoff_max_s"),
        ({"retry_timeout_s": 1, "targets_max_age_s": 0.5}, "targets_max_age_s"),
    ],
)
def test_bad_values_name_the_field(values: dict, field: str) -> None:
    with pytest.raises(ValidationError, match=field):
        LinkConfig(**values)


def test_validation_touches_no_port(tmp_path) -> None:
    # A port that does not exist is fine at validation time: the link opens it later.
    cfg = LinkConfig(protocol="framed", port=str(tmp_path / "no-such-tty"))
    assert cfg.port.endswith("no-such-tty")
