"""The examples in firmware_link's docstrings are run, so they stay true."""

from __future__ import annotations

import doctest
import importlib

import pytest

MODULES = ["firmware_link", "firmware_link.codec", "firmware_link.cobs",
           "firmware_link.targets", "firmware_link.vectors", "firmware_link.modbus_map"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name: str) -> None:
    result = doctest.testmod(importlib.import_module(name))
    assert result.attempted > 0 and result.failed == 0
