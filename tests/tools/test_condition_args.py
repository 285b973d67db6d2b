"""The evaluation commands' shared condition options."""

from __future__ import annotations

import argparse

import pytest

from tomato_edge_tools._condition_args import add_condition_arguments, requested_conditions


def _parse(*argv: str) -> argparse.Namespace:
    parser = argparse.ArgumentParser()
    add_condition_arguments(parser, scored="the scenes")
    return parser.parse_args(list(argv))


def test_all_puts_default_first_and_names_each_condition_once():
    from edge.sim.conditions import CONDITIONS

    names = requested_conditions(_parse("--conditions", "all", "--condition", "backlit"))
    assert names == ["default", *CONDITIONS]


def test_named_conditions_keep_their_order_without_default():
    assert requested_conditions(_parse("--condition", "led_cast", "--condition", "backlit",
                                       "--condition", "led_cast")) == ["led_cast", "backlit"]


def test_an_unknown_name_is_refused_with_the_known_ones():
    with pytest.raises(SystemExit, match="--condition: no condition 'dusk'; known: default, backlit"):
        requested_conditions(_parse("--condition", "dusk"))
