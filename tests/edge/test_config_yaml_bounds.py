"""The config's YAML loader: what it accepts round-trips, what exceeds its bounds is refused."""

from __future__ import annotations

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from edge.config import MAX_YAML_DEPTH, MAX_YAML_NODES, parse_yaml
from edge.errors import ConfigError

SETTINGS = settings(max_examples=60, deadline=None)

scalars = st.one_of(st.none(), st.booleans(), st.integers(-10**6, 10**6),
                    st.floats(allow_nan=False, allow_infinity=False, width=32),
                    st.text(st.characters(codec="utf-8", categories=("L", "N", "P", "Zs")), max_size=12))
# Plain words that YAML reads back as themselves (not 'yes', 'null', '0x1f'...).
keys = st.from_regex(r"[a-z][a-z0-9_]{0,7}", fullmatch=True).filter(lambda k: yaml.safe_load(k) == k)
trees = st.recursive(scalars, lambda inner: st.lists(inner, max_size=5) | st.dictionaries(keys, inner, max_size=5),
                     max_leaves=40)


def nodes(value) -> int:
    """Nodes the document of ``value`` composes to: a collection, its keys and its values."""
    if isinstance(value, dict):
        return 1 + sum(1 + nodes(v) for v in value.values())
    if isinstance(value, list):
        return 1 + sum(nodes(v) for v in value)
    return 1


def depth(value) -> int:
    children = list(value.values()) if isinstance(value, dict) else value if isinstance(value, list) else []
    return 1 + max((depth(c) for c in children), default=0)


@SETTINGS
@given(tree=trees, wrap=st.integers(0, MAX_YAML_DEPTH + 8))
def test_a_document_within_the_bounds_round_trips_and_a_deeper_one_is_refused(tree, wrap):
    for _ in range(wrap):
        tree = [tree]
    text = yaml.safe_dump(tree)
    if depth(tree) > MAX_YAML_DEPTH:
        with pytest.raises(ConfigError, match=f"deeper than {MAX_YAML_DEPTH} levels"):
            parse_yaml(text)
    else:
        assert parse_yaml(text) == tree


def alias_chain(levels: int, fan_out: int) -> tuple[str, int]:
    """A document of ``levels`` anchors, each a list of ``fan_out`` aliases of the one before.

    Returns the text and the number of nodes it expands to.
    """
    lines = [f"a0: &a0 [{', '.join(['x'] * fan_out)}]"]
    weight = 1 + fan_out
    total = 1 + 1 + weight
    for i in range(1, levels):
        lines.append(f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * fan_out)}]")
        weight = 1 + fan_out * weight
        total += 1 + weight
    return "\n".join(lines) + "\n", total


@SETTINGS
@given(levels=st.integers(1, 12), fan_out=st.integers(1, 12))
def test_aliases_are_refused_exactly_beyond_the_expanded_size(levels, fan_out):
    text, expanded = alias_chain(levels, fan_out)
    if expanded > MAX_YAML_NODES:
        with pytest.raises(ConfigError, match="through aliases") as err:
            parse_yaml(text)
        assert len(str(err.value)) < 300
    else:
        data = parse_yaml(text)
        assert nodes(data) == expanded
        assert len(data[f"a{levels - 1}"]) == fan_out


@SETTINGS
@given(mapping=st.dictionaries(keys, st.integers(), min_size=1, max_size=8), data=st.data())
def test_a_key_given_twice_is_refused_naming_it(mapping, data):
    items = list(mapping.items())
    assert parse_yaml("".join(f"{k}: {v}\n" for k, v in items)) == mapping
    again = data.draw(st.sampled_from(items))
    at = data.draw(st.integers(0, len(items)))
    items.insert(at, (again[0], 0))
    with pytest.raises(ConfigError, match=f"key '{again[0]}' is given twice"):
        parse_yaml("".join(f"{k}: {v}\n" for k, v in items))


@SETTINGS
@given(links=st.integers(1, MAX_YAML_DEPTH + 8))
def test_aliases_of_nested_nodes_are_refused_beyond_the_depth(links):
    # Each anchor wraps the one before in a list: short text, deep data.
    lines = ["a0: &a0 [x]"] + [f"a{i}: &a{i} [*a{i - 1}]" for i in range(1, links)]
    deepest = 1 + links + 1                 # the root mapping, the lists, the scalar
    if deepest > MAX_YAML_DEPTH:
        with pytest.raises(ConfigError, match="deeper than .* through aliases"):
            parse_yaml("\n".join(lines))
    else:
        assert depth(parse_yaml("\n".join(lines))) == deepest


@pytest.mark.parametrize("text, message", [
    ("a: &a [*a]\n", "refers to a node that contains it"),         # a list that holds itself
    ("a: &a {b: *a}\n", "refers to a node that contains it"),      # a mapping that holds itself
    ("a: " + "[" * 50_000 + "]" * 50_000 + "\n", "deeper than"),   # past Python's recursion limit
    ("a: 1" + "0" * 5000 + "\n", "over 4096 characters"),          # int() refuses over 4300 digits
])
def test_documents_that_would_crash_the_loader_are_refused(text, message):
    with pytest.raises(ConfigError, match=message):
        parse_yaml(text)


def test_a_merge_key_override_is_not_a_repeat():
    assert parse_yaml("base: &b {x: 1, y: 2}\nc: {<<: *b, x: 3}\n")["c"] == {"x": 3, "y": 2}
