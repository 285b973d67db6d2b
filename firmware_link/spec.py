"""Load and check the message specification (``messages.yaml``).

The spec is the one definition of the wire messages. This module turns it into
frozen records (:class:`Spec`, :class:`MessageSpec`, ...) that the Python codec packs
from and that :mod:`firmware_link.cgen` turns into the C header. It also computes the
schema hash carried in HELLO.

Notes
-----
The schema hash is the CRC-32 of a canonical JSON rendering of everything that
affects the bytes on the wire (names, ids, types, limits, enum values) and nothing
else: editing a ``doc`` string keeps the hash, renumbering an enum changes it.
"""

from __future__ import annotations

import functools
import json
import logging
import zlib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from .errors import SpecError

logger = logging.getLogger(__name__)

__all__ = [
    "SPEC_PATH",
    "TYPES",
    "ArraySpec",
    "FieldSpec",
    "MessageSpec",
    "Spec",
    "StructSpec",
    "load_spec",
    "parse_spec",
]

SPEC_PATH = Path(__file__).with_name("messages.yaml")


@dataclass(frozen=True)
class WireType:
    """One fixed-size integer type on the wire."""

    name: str
    struct_code: str
    size: int
    min: int
    max: int
    c_type: str


def _int_type(name: str, code: str, size: int, signed: bool) -> WireType:
    bits = 8 * size
    lo, hi = (-(1 << (bits - 1)), (1 << (bits - 1)) - 1) if signed else (0, (1 << bits) - 1)
    return WireType(name, code, size, lo, hi, f"{'int' if signed else 'uint'}{bits}_t")


#: The integer types a field may have, keyed by their spec name.
TYPES: dict[str, WireType] = {
    t.name: t
    for t in (
        _int_type("u8", "B", 1, False),
        _int_type("i8", "b", 1, True),
        _int_type("u16", "H", 2, False),
        _int_type("i16", "h", 2, True),
        _int_type("u32", "I", 4, False),
        _int_type("i32", "i", 4, True),
        _int_type("u64", "Q", 8, False),
        _int_type("i64", "q", 8, True),
    )
}

#: The frame header the codec implements; the spec must declare exactly this.
EXPECTED_HEADER = (("version", "u8"), ("msg_type", "u8"), ("seq", "u16"))
CRC_SIZE = 2
#: HELLO's id and layout, the same in every protocol version: a HELLO is decoded
#: whatever its header version, so a peer built from another spec can be named
#: and refused by its schema hash instead of being dropped as line noise.
EXPECTED_HELLO = (0x01, (("protocol_version", "u8"), ("role", "u8"), ("device_id", "u16"),
                         ("schema_hash", "u32")))


@dataclass(frozen=True)
class FieldSpec:
    """One scalar field: ``name``, wire ``type`` and optional limits."""

    name: str
    type: WireType
    doc: str = ""
    enum: str | None = None
    flags: str | None = None
    max: int | None = None


@dataclass(frozen=True)
class StructSpec:
    """A fixed-size record that a message repeats (the target)."""

    name: str
    doc: str
    fields: tuple[FieldSpec, ...]

    @property
    def size(self) -> int:
        """Bytes of one record."""
        return sum(f.type.size for f in self.fields)


@dataclass(frozen=True)
class ArraySpec:
    """A repeated struct whose length is given by an earlier field."""

    name: str
    struct: StructSpec
    count_field: str
    max: int


@dataclass(frozen=True)
class MessageSpec:
    """One message: id, direction, scalar fields, optional trailing array."""

    name: str
    type_id: int
    direction: str
    doc: str
    fields: tuple[FieldSpec, ...]
    array: ArraySpec | None = None

    @property
    def fixed_size(self) -> int:
        """Bytes of the scalar fields (the whole payload without an array)."""
        return sum(f.type.size for f in self.fields)

    @property
    def max_size(self) -> int:
        """Bytes of the largest payload this message can have."""
        extra = self.array.max * self.array.struct.size if self.array else 0
        return self.fixed_size + extra

    def field(self, name: str) -> FieldSpec:
        """Return the scalar field called ``name``."""
        for f in self.fields:
            if f.name == name:
                return f
        raise KeyError(name)


@dataclass(frozen=True)
class Spec:
    """The whole message specification, checked."""

    protocol_version: int
    header: tuple[FieldSpec, ...]
    enums: dict[str, dict[str, int]]
    enum_docs: dict[str, str]
    flags: dict[str, dict[str, int]]
    flag_docs: dict[str, str]
    structs: dict[str, StructSpec]
    messages: tuple[MessageSpec, ...]
    schema_hash: int

    @property
    def header_size(self) -> int:
        """Bytes of the frame header."""
        return sum(f.type.size for f in self.header)

    @property
    def max_payload(self) -> int:
        """Bytes of the largest payload of any message."""
        return max(m.max_size for m in self.messages)

    @property
    def max_raw(self) -> int:
        """Bytes of the largest un-stuffed frame: header, payload, CRC."""
        return self.header_size + self.max_payload + CRC_SIZE

    @property
    def max_block(self) -> int:
        """Bytes of the largest COBS block between two 0x00 delimiters.

        COBS adds one code byte, plus one per full run of 254 non-zero bytes.
        """
        return self.max_raw + 1 + self.max_raw // 254

    def message(self, name: str) -> MessageSpec:
        """Return the message called ``name``."""
        for m in self.messages:
            if m.name == name:
                return m
        raise KeyError(name)

    def message_by_id(self, type_id: int) -> MessageSpec | None:
        """Return the message with id ``type_id``, or None if there is none."""
        for m in self.messages:
            if m.type_id == type_id:
                return m
        return None


def _require(cond: bool, where: str, what: str) -> None:
    if not cond:
        raise SpecError(f"messages spec: {where}: {what}")


def _ident(value: Any, where: str) -> str:
    _require(
        isinstance(value, str) and value.isidentifier() and value == value.lower(),
        where,
        f"name must be a lower-case identifier, got {value!r}",
    )
    return value


def _parse_field(raw: Any, where: str, enums: dict, flags: dict) -> FieldSpec:
    _require(isinstance(raw, dict), where, f"field must be a mapping, got {raw!r}")
    unknown = set(raw) - {"name", "type", "doc", "enum", "flags", "max"}
    _require(not unknown, where, f"unknown keys {sorted(unknown)}")
    name = _ident(raw.get("name"), where)
    where = f"{where}.{name}"
    type_name = raw.get("type")
    _require(type_name in TYPES, where, f"type must be one of {sorted(TYPES)}, got {type_name!r}")
    wtype = TYPES[type_name]
    enum = raw.get("enum")
    _require(enum is None or enum in enums, where, f"unknown enum {enum!r}")
    flag_set = raw.get("flags")
    _require(flag_set is None or flag_set in flags, where, f"unknown flags {flag_set!r}")
    fmax = raw.get("max")
    if fmax is not None:
        _require(
            isinstance(fmax, int) and wtype.min <= fmax <= wtype.max,
            where,
            f"max {fmax!r} does not fit {type_name}",
        )
    if enum is not None:
        _require(
            all(wtype.min <= v <= wtype.max for v in enums[enum].values()),
            where,
            f"enum {enum} values do not fit {type_name}",
        )
    return FieldSpec(name, wtype, str(raw.get("doc", "")), enum, flag_set, fmax)


def _parse_named_values(raw: Any, where: str) -> tuple[dict[str, dict[str, int]], dict[str, str]]:
    _require(isinstance(raw, dict), where, "must be a mapping")
    values: dict[str, dict[str, int]] = {}
    docs: dict[str, str] = {}
    for name, body in raw.items():
        w = f"{where}.{_ident(name, where)}"
        _require(isinstance(body, dict) and isinstance(body.get("values"), dict), w, "needs values")
        vals = body["values"]
        for k, v in vals.items():
            _ident(k, w)
            _require(isinstance(v, int) and not isinstance(v, bool) and v >= 0, w, f"{k}={v!r}")
        _require(len(set(vals.values())) == len(vals), w, "values must be distinct")
        values[name] = dict(vals)
        docs[name] = str(body.get("doc", ""))
    return values, docs


def parse_spec(data: Any) -> Spec:
    """Check a loaded spec mapping and return it as a :class:`Spec`.

    Parameters
    ----------
    data : dict
        The YAML document, as loaded by ``yaml.safe_load``.

    Returns
    -------
    Spec
        The checked specification with its schema hash.

    Raises
    ------
    SpecError
        Naming the first inconsistency found (unknown type, duplicate id, ...).
    """
    _require(isinstance(data, dict), "top", "must be a mapping")
    unknown = set(data) - {"protocol_version", "header", "enums", "flags", "structs", "messages"}
    _require(not unknown, "top", f"unknown keys {sorted(unknown)}")
    version = data.get("protocol_version")
    _require(isinstance(version, int) and 1 <= version <= 255, "protocol_version", f"{version!r}")

    enums, enum_docs = _parse_named_values(data.get("enums", {}), "enums")
    flags, flag_docs = _parse_named_values(data.get("flags", {}), "flags")

    header = tuple(
        _parse_field(f, "header", enums, flags) for f in data.get("header") or ()
    )
    _require(
        tuple((f.name, f.type.name) for f in header) == EXPECTED_HEADER,
        "header",
        f"must be {EXPECTED_HEADER}, the layout codec.py implements",
    )

    structs: dict[str, StructSpec] = {}
    for sname, body in (data.get("structs") or {}).items():
        w = f"structs.{_ident(sname, 'structs')}"
        _require(isinstance(body, dict) and body.get("fields"), w, "needs fields")
        fields = tuple(_parse_field(f, w, enums, flags) for f in body["fields"])
        structs[sname] = StructSpec(sname, str(body.get("doc", "")), fields)

    messages: list[MessageSpec] = []
    for raw in data.get("messages") or ():
        _require(isinstance(raw, dict), "messages", f"entry must be a mapping, got {raw!r}")
        name = _ident(raw.get("name"), "messages")
        w = f"messages.{name}"
        type_id = raw.get("id")
        _require(isinstance(type_id, int) and 1 <= type_id <= 255, w, f"id {type_id!r}")
        direction = raw.get("direction")
        _require(direction in ("both", "to_controller", "to_appliance"), w, f"direction {direction!r}")
        fields = tuple(_parse_field(f, w, enums, flags) for f in raw.get("fields") or ())
        _require(len({f.name for f in fields}) == len(fields), w, "duplicate field names")
        array = None
        if "array" in raw:
            a = raw["array"]
            _require(isinstance(a, dict), w, "array must be a mapping")
            _require(a.get("struct") in structs, w, f"array struct {a.get('struct')!r} unknown")
            count_name = a.get("count_field")
            counts = [f for f in fields if f.name == count_name]
            _require(len(counts) == 1, w, f"count_field {count_name!r} is not a field")
            amax = a.get("max")
            _require(isinstance(amax, int) and amax >= 1, w, f"array max {amax!r}")
            _require(counts[0].max == amax, w, "count_field max must equal array max")
            array = ArraySpec(_ident(a.get("name"), w), structs[a["struct"]], count_name, amax)
        messages.append(MessageSpec(name, type_id, direction, str(raw.get("doc", "")), fields, array))
    _require(bool(messages), "messages", "at least one message is needed")
    _require(len({m.type_id for m in messages}) == len(messages), "messages", "duplicate ids")
    _require(len({m.name for m in messages}) == len(messages), "messages", "duplicate names")
    hellos = [m for m in messages if m.name == "hello"]
    _require(
        len(hellos) == 1 and hellos[0].array is None
        and (hellos[0].type_id, tuple((f.name, f.type.name) for f in hellos[0].fields))
        == EXPECTED_HELLO,
        "messages.hello",
        f"must be id {EXPECTED_HELLO[0]:#04x} with fields {EXPECTED_HELLO[1]} in every protocol "
        "version, the layout codec.py decodes across versions",
    )

    spec_wo_hash = Spec(version, header, enums, enum_docs, flags, flag_docs, structs,
                        tuple(messages), 0)
    return Spec(version, header, enums, enum_docs, flags, flag_docs, structs, tuple(messages),
                _schema_hash(spec_wo_hash))


def _fields_canon(fields: tuple[FieldSpec, ...]) -> list:
    return [[f.name, f.type.name, f.enum, f.flags, f.max] for f in fields]


def _schema_hash(spec: Spec) -> int:
    canon = {
        "protocol_version": spec.protocol_version,
        "header": _fields_canon(spec.header),
        "enums": spec.enums,
        "flags": spec.flags,
        "structs": {k: _fields_canon(s.fields) for k, s in spec.structs.items()},
        "messages": [
            [m.name, m.type_id, m.direction, _fields_canon(m.fields),
             [m.array.name, m.array.struct.name, m.array.count_field, m.array.max]
             if m.array else None]
            for m in spec.messages
        ],
    }
    text = json.dumps(canon, sort_keys=True, separators=(",", ":"))
    return zlib.crc32(text.encode("utf-8")) & 0xFFFFFFFF


@functools.lru_cache(maxsize=4)
def load_spec(path: Path | str | None = None) -> Spec:
    """Read and check a spec file (default: the packaged ``messages.yaml``).

    Parameters
    ----------
    path : Path or str, optional
        Spec file to read; the packaged one when omitted.

    Returns
    -------
    Spec
        The checked specification.

    Raises
    ------
    SpecError
        If the file cannot be read or parsed, or is inconsistent.
    """
    p = Path(path) if path is not None else SPEC_PATH
    try:
        data = yaml.safe_load(p.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise SpecError(f"cannot load message spec {p}: {exc}") from exc
    return parse_spec(data)
