"""The spec file is the one definition: Python bindings, C header and README follow it."""

from __future__ import annotations

import copy
import dataclasses

import pytest
import yaml

from firmware_link import cgen, docs
from firmware_link.errors import SpecError
from firmware_link.messages import MESSAGE_CLASSES, check_bindings
from firmware_link.spec import SPEC_PATH, load_spec, parse_spec

RAW = yaml.safe_load(SPEC_PATH.read_text())


def _mutate(fn) -> dict:
    data = copy.deepcopy(RAW)
    fn(data)
    return data


def test_packaged_spec_loads_and_python_matches_it() -> None:
    spec = load_spec()
    check_bindings(spec)
    assert {m.name for m in spec.messages} >= {"hello", "targets", "status", "command", "ack",
                                                "nack"}
    assert spec.message("targets").array.max == 8
    assert spec.protocol_version == 2
    assert spec.max_block == 188  # 8 targets of 21 bytes


def test_protocol_2_is_protocol_1_plus_the_track_fields() -> None:
    # Rebuilt from today's file, protocol 1 must hash to what its firmware carries
    # in HELLO (the README of protocol 1 and c/tl_messages.h said 0x9fec3ac4): so
    # the old schema is known exactly, and the new one differs from it.
    def to_v1(d: dict) -> None:
        d["protocol_version"] = 1
        fields = d["structs"]["target"]["fields"]
        assert [f["name"] for f in fields[-2:]] == ["track_id", "frames_fused"]
        del fields[-2:]

    v1 = parse_spec(_mutate(to_v1))
    assert v1.schema_hash == 0x9FEC3AC4 and v1.max_block == 148
    current = load_spec()
    assert current.schema_hash != v1.schema_hash
    assert [(f.name, f.type.name) for f in current.structs["target"].fields[-2:]] == [
        ("track_id", "u32"), ("frames_fused", "u8")]
    # every field at its natural alignment within the record
    offset = 0
    for f in current.structs["target"].fields:
        assert offset % f.type.size == 0, f.name
        offset += f.type.size


def test_c_header_is_generated_from_the_spec() -> None:
    assert cgen.HEADER_PATH.read_text() == cgen.generate_header(), (
        "firmware_link/c/tl_messages.h is stale: run python -m firmware_link.cgen")
    assert cgen.main(["--check"]) == 0
    header = cgen.generate_header()
    assert f"#define TL_SCHEMA_HASH 0x{load_spec().schema_hash:08x}ul" in header


def test_readme_generated_sections_are_fresh() -> None:
    text = docs.README_PATH.read_text()
    assert docs.update_readme(text) == text, "run python -m firmware_link.docs"
    assert "| 0x02 | TARGETS |" in text and "`target0_x`" in text and "`unit_id`" in text


def test_doc_edit_keeps_hash_wire_edit_changes_it() -> None:
    base = parse_spec(RAW).schema_hash
    doc_only = _mutate(lambda d: d["messages"][0].__setitem__("doc", "reworded"))
    assert parse_spec(doc_only).schema_hash == base
    renumbered = _mutate(lambda d: d["enums"]["command"]["values"].__setitem__("pause", 9))
    assert parse_spec(renumbered).schema_hash != base
    retyped = _mutate(lambda d: d["structs"]["target"]["fields"][3].__setitem__("type", "u32"))
    assert parse_spec(retyped).schema_hash != base


@pytest.mark.parametrize(
    ("mutate", "match"),
    [
        # a type the codec does not know
        (lambda d: d["messages"][0]["fields"][0].__setitem__("type", "f32"), "type must be"),
        # two messages with one id
        (lambda d: d["messages"][1].__setitem__("id", 1), "duplicate ids"),
        # the array's count field must carry the same max as the array
        (lambda d: d["messages"][1]["fields"][2].__setitem__("max", 9), "count_field max"),
        # an enum value that does not fit the field's type
        (lambda d: d["enums"]["role"]["values"].__setitem__("appliance", 300), "do not fit"),
        # the header is fixed by codec.py
        (lambda d: d["header"][2].__setitem__("type", "u8"), "header"),
        # typos are errors, not ignored keys
        (lambda d: d.__setitem__("mesages", []), "unknown keys"),
        (lambda d: d["messages"][0]["fields"][0].__setitem__("maxx", 3), "unknown keys"),
        # a field referring to an enum that does not exist
        (lambda d: d["messages"][4]["fields"][0].__setitem__("enum", "nope"), "unknown enum"),
        # HELLO is decoded across versions, so its layout may never change
        (lambda d: d["messages"][0]["fields"][2].__setitem__("type", "u32"), "messages.hello"),
        (lambda d: d["messages"][0].__setitem__("id", 0x09), "messages.hello"),
    ],
)
def test_bad_spec_is_refused_with_a_clear_error(mutate, match: str) -> None:
    with pytest.raises(SpecError, match=match):
        parse_spec(_mutate(mutate))


def test_unreadable_spec_file_is_a_spec_error(tmp_path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("messages: [unclosed")
    with pytest.raises(SpecError, match="cannot load"):
        load_spec(bad)


def test_bindings_check_catches_a_drifted_spec() -> None:
    renamed = _mutate(lambda d: d["messages"][3]["fields"][0].__setitem__("name", "count"))
    with pytest.raises(SpecError, match="Heartbeat fields"):
        check_bindings(parse_spec(renamed))
    renumbered = _mutate(lambda d: d["enums"]["state"]["values"].__setitem__("fault", 7))
    with pytest.raises(SpecError, match="enum state"):
        check_bindings(parse_spec(renumbered))


def test_every_message_class_is_frozen() -> None:
    for cls in MESSAGE_CLASSES.values():
        assert dataclasses.is_dataclass(cls)
        assert cls.__dataclass_params__.frozen  # type: ignore[attr-defined]
