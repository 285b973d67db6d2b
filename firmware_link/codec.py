"""Frame codec: encoder and pure incremental decoder for the framed serial link.

Frame layout (all integers little-endian)::

    on the wire
    +------+--------------------------------------------------+------+
    | 0x00 |  COBS( header | payload | crc16 )   (no 0x00)    | 0x00 |
    +------+--------------------------------------------------+------+
      the leading 0x00 ends any garbage the receiver holds, the trailing one
      ends this frame; a run of 0x00 is an empty frame and is ignored

    inside the COBS block
    +---------+----------+-----------+-----------------------+-----------+
    | version | msg_type |    seq    |  payload              |   crc16   |
    |   u8    |    u8    |  u16 LE   |  fixed layout per     |  u16 LE   |
    |         |          |           |  msg_type (spec file) |           |
    +---------+----------+-----------+-----------------------+-----------+
    |<------------- crc16 covers these bytes ----------------->|
      crc16 = CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF)

    TARGETS payload (181 bytes with 8 targets)
    +-----------+--------------+-------+-----------------------------------+
    | frame_seq | t_capture_us | count | count x target (21 bytes)         |
    |   u32     |     u64      |  u8   | x,y,z i32 0.1 mm, score u16,      |
    |           |              | <= 8  | flags u16, track_id u32 (0: none),|
    |           |              |       | frames_fused u8                   |
    +-----------+--------------+-------+-----------------------------------+

The decoder takes bytes in any slicing and returns, for each block between two
0x00, either a :class:`Frame` or a :class:`BadFrame` naming why it was refused.
It never raises on input. A block is checked in this order, the first failure
naming the reason; the C parser (``c/tl_frame.c``) uses the same order, so both
sides count a damaged stream the same way:

    oversized  more than ``max_block`` bytes without a 0x00 (counted at once,
               the rest is dropped up to the next 0x00)
    cobs       a code byte points past the end of the block (truncated frame)
    short      fewer bytes than header + CRC
    crc        checksum mismatch
    version    header version is not ``protocol_version`` (but a HELLO, whose
               layout every version keeps, is decoded whatever its version, so
               the receiver can name the peer's schema and refuse it)
    type       unknown ``msg_type``
    length     payload length does not match the type (or its ``count``)
    value      an enum, a ``max`` limit or ``count`` out of range
"""

from __future__ import annotations

import itertools
import logging
import struct
from collections import Counter
from dataclasses import dataclass, field

from .cobs import cobs_decode, cobs_encode, crc16_ccitt_false
from .errors import EncodeError
from .messages import ENUM_CLASSES, MESSAGE_CLASSES, Message, TargetRecord
from .spec import FieldSpec, MessageSpec, Spec, load_spec

logger = logging.getLogger(__name__)

__all__ = [
    "BAD_REASONS",
    "SPEC",
    "BadFrame",
    "Decoder",
    "Frame",
    "decode_block",
    "encode",
    "encode_raw",
    "type_id_of",
]

#: The one spec the codec is built from.
SPEC: Spec = load_spec()

#: Why a block was refused, in the order the checks run (C: ``tl_bad_reason``).
BAD_REASONS = ("oversized", "cobs", "short", "crc", "version", "type", "length", "value")

_HEADER = struct.Struct("<BBH")
_CRC = struct.Struct("<H")
_MIN_RAW = _HEADER.size + _CRC.size
# Spec properties are computed; read them once, not per frame.
_MAX_BLOCK = SPEC.max_block
_VERSION = SPEC.protocol_version
_HELLO_ID = SPEC.message("hello").type_id


@dataclass(frozen=True, slots=True)
class Frame:
    """One good frame: its header and the decoded message.

    ``block`` is the COBS block it came in (for the frame ring); it takes no part
    in comparisons.
    """

    msg_type: int
    seq: int
    message: Message
    block: bytes = field(default=b"", compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class BadFrame:
    """One refused block.

    ``msg_type`` and ``seq`` are set when the CRC held (reasons ``version``,
    ``type``, ``length``, ``value``), so the receiver may NACK the frame.
    ``block`` holds the first bytes of the refused block, for the log.
    """

    reason: str
    msg_type: int | None = None
    seq: int | None = None
    block: bytes = b""


def _struct_code(fields: tuple[FieldSpec, ...]) -> str:
    return "".join(f.type.struct_code for f in fields)


class _MessageCodec:
    """Packs and unpacks one message type, from its spec entry."""

    def __init__(self, mspec: MessageSpec) -> None:
        self.spec = mspec
        self.type_id = mspec.type_id
        self.cls = MESSAGE_CLASSES[mspec.name]
        self.array = mspec.array
        names = [f.name for f in mspec.fields]
        # Fields with a limit the struct module does not check: enums and `max`.
        self.checks = [
            (i, f, set(SPEC.enums[f.enum].values()) if f.enum else None)
            for i, f in enumerate(mspec.fields)
            if f.enum or f.max is not None
        ]
        self.enum_fields = [(i, ENUM_CLASSES[f.enum]) for i, f in enumerate(mspec.fields) if f.enum]
        if self.array is None:
            self.names = names
            self.struct = struct.Struct("<" + _struct_code(mspec.fields))
            return
        self.count_index = names.index(self.array.count_field)
        self.names = [n for n in names if n != self.array.count_field] + [self.array.name]
        base = "<" + _struct_code(mspec.fields)
        rec = _struct_code(self.array.struct.fields)
        # One precompiled struct per count: no format building on the hot path.
        self.structs = [struct.Struct(base + rec * n) for n in range(self.array.max + 1)]
        self.fixed = struct.Struct(base)
        self.rec_size = self.array.struct.size
        self.rec_len = len(self.array.struct.fields)
        self.rec_checks = [
            (i, f) for i, f in enumerate(self.array.struct.fields) if f.max is not None
        ]

    # -- encode ---------------------------------------------------------------
    def pack(self, msg: Message) -> bytes:
        values = [getattr(msg, n) for n in self.names]
        if self.array is None:
            st = self.struct
            scalars = values
        else:
            records = values.pop()
            n = len(records)
            if n > self.array.max:
                raise EncodeError(
                    f"{self.spec.name}: {n} {self.array.name} exceed the maximum of {self.array.max}"
                )
            values.insert(self.count_index, n)
            scalars = values
            for r in records:
                if len(r) != self.rec_len:
                    raise EncodeError(f"{self.spec.name}: record {r!r} needs {self.rec_len} fields")
            st = self.structs[n]
            values = values + list(itertools.chain.from_iterable(records))
        self._check_limits(scalars, msg)
        try:
            return st.pack(*values)
        except struct.error as exc:
            raise EncodeError(self._explain(scalars, msg, exc)) from exc

    def _check_limits(self, scalars: list, msg: Message) -> None:
        for i, f, allowed in self.checks:
            v = scalars[i]
            if allowed is not None and v not in allowed:
                raise EncodeError(f"{self.spec.name}.{f.name}={v!r} is not one of {sorted(allowed)}")
            if f.max is not None and isinstance(v, int) and v > f.max:
                raise EncodeError(f"{self.spec.name}.{f.name}={v!r} exceeds its maximum {f.max}")
        if self.array is not None:
            for k, r in enumerate(getattr(msg, self.array.name)):
                for i, f in self.rec_checks:
                    if isinstance(r[i], int) and r[i] > f.max:
                        raise EncodeError(
                            f"{self.spec.name}.{self.array.name}[{k}].{f.name}={r[i]!r} "
                            f"exceeds its maximum {f.max}"
                        )

    def _explain(self, scalars: list, msg: Message, exc: struct.error) -> str:
        pairs = list(zip(self.spec.fields, scalars, strict=True))
        if self.array is not None:
            for k, r in enumerate(getattr(msg, self.array.name)):
                pairs += [
                    (dataclass_field, v)
                    for dataclass_field, v in zip(self.array.struct.fields, r, strict=True)
                ]
                del k
        for f, v in pairs:
            if isinstance(v, bool) or not isinstance(v, int):
                return f"{self.spec.name}.{f.name}={v!r} is not an integer"
            if not f.type.min <= v <= f.type.max:
                return f"{self.spec.name}.{f.name}={v!r} does not fit {f.type.name}"
        return f"{self.spec.name}: {exc}"

    # -- decode ---------------------------------------------------------------
    def unpack(self, payload: bytes) -> Message | str:
        """Return the message, or the bad-frame reason ("length" or "value")."""
        n_bytes = len(payload)
        if self.array is None:
            if n_bytes != self.struct.size:
                return "length"
            values = list(self.struct.unpack(payload))
            records: tuple[TargetRecord, ...] | None = None
        else:
            if n_bytes < self.fixed.size:
                return "length"
            count = self.fixed.unpack_from(payload)[self.count_index]
            if count > self.array.max:
                return "value"
            if n_bytes != self.fixed.size + count * self.rec_size:
                return "length"
            flat = self.structs[count].unpack(payload)
            nfix = len(self.spec.fields)
            values = list(flat[:nfix])
            rl = self.rec_len
            records = tuple(
                TargetRecord(*flat[j : j + rl]) for j in range(nfix, len(flat), rl)
            )
            for r in records:
                for i, f in self.rec_checks:
                    if r[i] > f.max:
                        return "value"
        for i, f, allowed in self.checks:
            v = values[i]
            if (allowed is not None and v not in allowed) or (f.max is not None and v > f.max):
                return "value"
        for i, ecls in self.enum_fields:
            values[i] = ecls(values[i])
        if records is not None:
            del values[self.count_index]
            values.append(records)
        return self.cls(*values)


_CODECS_BY_ID: dict[int, _MessageCodec] = {}
_CODECS_BY_CLASS: dict[type, _MessageCodec] = {}
for _m in SPEC.messages:
    _c = _MessageCodec(_m)
    _CODECS_BY_ID[_m.type_id] = _c
    _CODECS_BY_CLASS[_c.cls] = _c
del _m, _c


def type_id_of(message_class: type) -> int:
    """Return the wire ``msg_type`` of a message class (e.g. ``Targets`` -> 2)."""
    return _CODECS_BY_CLASS[message_class].type_id


def encode_raw(message: Message, seq: int) -> bytes:
    """Return header | payload | crc16 for ``message``, before COBS.

    Raises
    ------
    EncodeError
        If a field does not fit its wire type or limit, or ``seq`` is not a u16.
    """
    codec = _CODECS_BY_CLASS.get(type(message))
    if codec is None:
        raise EncodeError(f"not a wire message: {type(message).__name__}")
    if isinstance(seq, bool) or not isinstance(seq, int) or not 0 <= seq <= 0xFFFF:
        raise EncodeError(f"seq={seq!r} is not a u16")
    raw = _HEADER.pack(_VERSION, codec.type_id, seq) + codec.pack(message)
    return raw + _CRC.pack(crc16_ccitt_false(raw))


def encode(message: Message, seq: int) -> bytes:
    """Return the bytes to write for ``message``: ``00 COBS(raw) 00``.

    Parameters
    ----------
    message : Message
        One of the dataclasses of :mod:`firmware_link.messages`.
    seq : int
        The sender's frame counter, 0..65535.

    Returns
    -------
    bytes
        The frame with both delimiters.

    Raises
    ------
    EncodeError
        If a field does not fit its wire type or limit.

    Examples
    --------
    >>> from firmware_link.messages import Command, CommandCode
    >>> encode(Command(CommandCode.PAUSE), seq=7).hex()
    '000402050704017b7c00'
    """
    return b"\x00" + cobs_encode(encode_raw(message, seq)) + b"\x00"


def decode_block(block: bytes) -> Frame | BadFrame:
    """Decode one COBS block (the bytes between two 0x00). Never raises.

    Parameters
    ----------
    block : bytes
        A non-empty block without its delimiters.

    Returns
    -------
    Frame or BadFrame
        The frame, or why it was refused (see the module docstring for the order).
    """
    head = bytes(block[:16])
    if len(block) > _MAX_BLOCK:
        return BadFrame("oversized", block=head)
    raw = cobs_decode(block)
    if raw is None:
        return BadFrame("cobs", block=head)
    if len(raw) < _MIN_RAW:
        return BadFrame("short", block=head)
    body = raw[:-2]
    if crc16_ccitt_false(body) != _CRC.unpack_from(raw, len(raw) - 2)[0]:
        return BadFrame("crc", block=head)
    version, msg_type, seq = _HEADER.unpack_from(body)
    foreign = version != _VERSION
    if foreign and msg_type != _HELLO_ID:
        return BadFrame("version", msg_type, seq, head)
    codec = _CODECS_BY_ID.get(msg_type)
    if codec is None:
        return BadFrame("type", msg_type, seq, head)
    result = codec.unpack(body[_HEADER.size :])
    if isinstance(result, str):
        # A foreign-version block that is no HELLO of the fixed layout is still
        # refused for its version, as it would have been before decoding.
        return BadFrame("version" if foreign else result, msg_type, seq, head)
    return Frame(msg_type, seq, result, bytes(block))


class Decoder:
    """Incremental decoder: feed bytes in any slicing, get frames out.

    It never raises on input, resynchronises at every 0x00, and counts what it
    refused. Not thread-safe: one decoder per receiving thread.

    Attributes
    ----------
    frames : int
        Good frames returned so far.
    bad_frames : int
        Blocks refused so far.
    bad_by_reason : collections.Counter
        ``bad_frames`` split by reason (keys from :data:`BAD_REASONS`).

    Examples
    --------
    >>> from firmware_link.messages import Command, CommandCode
    >>> wire = encode(Command(CommandCode.RESUME), seq=1)
    >>> d = Decoder()
    >>> d.feed(b"\\x13\\x37" + wire[:5]) + d.feed(wire[5:])
    [BadFrame(reason='cobs', msg_type=None, seq=None, block=b'\\x137'), Frame(msg_type=5, seq=1, message=Command(command=<CommandCode.RESUME: 2>))]
    """

    def __init__(self, *, max_block: int | None = None) -> None:
        self.max_block = _MAX_BLOCK if max_block is None else max_block
        self._buf = bytearray()
        self._discarding = False
        self.frames = 0
        self.bad_frames = 0
        self.bad_by_reason: Counter[str] = Counter()

    def reset(self) -> None:
        """Drop any partial block (after a reconnect); counters are kept."""
        self._buf.clear()
        self._discarding = False

    @property
    def pending(self) -> int:
        """Bytes held of a block whose closing 0x00 has not arrived yet."""
        return len(self._buf)

    def _bad(self, bad: BadFrame, out: list) -> None:
        self.bad_frames += 1
        self.bad_by_reason[bad.reason] += 1
        out.append(bad)

    def _take(self, chunk: bytes | memoryview, out: list) -> bool:
        """Append to the current block; False (and one bad frame) if it overflows."""
        if len(self._buf) + len(chunk) > self.max_block:
            head = bytes(self._buf[:16]) if self._buf else bytes(chunk[:16])
            self._buf.clear()
            self._discarding = True
            self._bad(BadFrame("oversized", block=head), out)
            return False
        self._buf += chunk
        return True

    def feed(self, data: bytes | bytearray | memoryview) -> list[Frame | BadFrame]:
        """Consume ``data``; return the frames and refusals it completed.

        Parameters
        ----------
        data : bytes-like
            Any number of bytes, in any slicing of the stream.

        Returns
        -------
        list of Frame or BadFrame
            In stream order; empty when no block was completed.
        """
        out: list[Frame | BadFrame] = []
        data = bytes(data)
        start = 0
        n = len(data)
        while start < n:
            zero = data.find(0, start)
            end = n if zero < 0 else zero
            if not self._discarding and end > start:
                self._take(memoryview(data)[start:end], out)
            if zero < 0:
                break
            if self._discarding:
                self._discarding = False
            elif self._buf:
                result = decode_block(bytes(self._buf))
                self._buf.clear()
                if isinstance(result, BadFrame):
                    self._bad(result, out)
                else:
                    self.frames += 1
                    out.append(result)
            start = zero + 1
        return out
