"""The examples in the picking path's docstrings are run, so they stay true."""

from __future__ import annotations

import doctest
import importlib

import pytest

MODULES = ["edge.picking.depth", "edge.picking.geometry", "edge.picking.kmeans", "edge.picking.morphology",
           "edge.picking.point", "edge.picking.ranker", "edge.picking.roi", "edge.picking.segment",
           "edge.picking.stem"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name: str) -> None:
    result = doctest.testmod(importlib.import_module(name))
    assert result.attempted > 0 and result.failed == 0
