"""Generate the C99 header ``c/tl_messages.h`` from ``messages.yaml``.

Usage::

    python -m firmware_link.cgen            # rewrite c/tl_messages.h
    python -m firmware_link.cgen --check    # exit 1 if it is out of date

The header holds the constants, enums, structs and the pack/unpack functions of
every message, as ``static inline`` C99 with explicit little-endian byte access,
so it compiles the same on any MCU whatever its endianness or alignment rules.
The hand-written framing (COBS, CRC, the parser state machine) is in
``c/tl_frame.c``. The tests regenerate the header and compare it with the
committed one, so the spec stays the one definition.
"""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

from .codec import BAD_REASONS
from .spec import FieldSpec, MessageSpec, Spec, StructSpec, load_spec

logger = logging.getLogger(__name__)

__all__ = ["HEADER_PATH", "generate_header", "main"]

HEADER_PATH = Path(__file__).with_name("c") / "tl_messages.h"


def _c_field(f: FieldSpec) -> str:
    return f"    {f.type.c_type} {f.name}; /* {f.doc} */"


def _put(f: FieldSpec, expr: str, offset: int) -> str:
    t = f.type.name
    if t in ("u8", "i8"):
        return f"    p[{offset}] = (uint8_t){expr};"
    bits = t[1:]
    cast = f"(uint{bits}_t)" if t.startswith("i") else ""
    return f"    tl_put_u{bits}(p + {offset}, {cast}{expr});"


def _get(f: FieldSpec, offset: int) -> str:
    t = f.type.name
    fn = f"tl_get_{t}"
    if t == "u8":
        return f"p[{offset}]"
    return f"{fn}(p + {offset})"


def _checks(fields: tuple[FieldSpec, ...], var: str, fail: str) -> list[str]:
    lines = []
    for f in fields:
        if f.enum:
            lines.append(f"    if (!tl_{f.enum}_valid({var}{f.name})) return {fail};")
        if f.max is not None:
            lines.append(f"    if ({var}{f.name} > {f.max}u) return {fail};")
    return lines


def _struct_block(s: StructSpec) -> list[str]:
    return [f"/* {s.doc} */", "typedef struct {", *(_c_field(f) for f in s.fields),
            f"}} tl_{s.name}_t;", f"#define TL_{s.name.upper()}_SIZE {s.size}u", ""]


def _message_block(m: MessageSpec) -> list[str]:
    up = m.name.upper()
    out = [f"/* {up} (0x{m.type_id:02x}, {m.direction}): {m.doc} */", "typedef struct {"]
    out += [_c_field(f) for f in m.fields]
    if m.array:
        out.append(f"    tl_{m.array.struct.name}_t {m.array.name}[{m.array.max}];")
    out.append(f"}} tl_{m.name}_msg_t;")
    out.append(f"#define TL_{up}_FIXED_SIZE {m.fixed_size}u")
    out.append(f"#define TL_{up}_MAX_SIZE {m.max_size}u")
    out.append("")

    # pack
    out.append(f"/* Write the payload of m to p (TL_{up}_MAX_SIZE bytes); return its length,")
    out.append(" * or 0 if a field breaks its limit (nothing is clipped). */")
    out.append(f"static inline size_t tl_pack_{m.name}(const tl_{m.name}_msg_t *m, uint8_t *p)")
    out.append("{")
    out += _checks(m.fields, "m->", "0")
    off = 0
    for f in m.fields:
        out.append(_put(f, f"m->{f.name}", off))
        off += f.type.size
    if m.array:
        a = m.array
        out.append("    {")
        out.append("        size_t i;")
        out.append(f"        for (i = 0; i < m->{a.count_field}; ++i) {{")
        out.append(f"            const tl_{a.struct.name}_t *r = &m->{a.name}[i];")
        out.append(f"            uint8_t *q = p + {off} + i * {a.struct.size}u;")
        roff = 0
        for f in a.struct.fields:
            if f.max is not None:
                out.append(f"            if (r->{f.name} > {f.max}u) return 0;")
            out.append("        " + _put(f, f"r->{f.name}", roff).replace("(p + ", "(q + ")
                       .replace("p[", "q["))
            roff += f.type.size
        out.append("        }")
        out.append("    }")
        out.append(f"    return {off}u + (size_t)m->{a.count_field} * {a.struct.size}u;")
    else:
        out.append(f"    return {off}u;")
    out.append("}")
    out.append("")

    # unpack
    out.append("/* Read a payload of n bytes into m; TL_BAD_NONE, TL_BAD_LENGTH or TL_BAD_VALUE. */")
    out.append(f"static inline tl_bad_reason_t tl_unpack_{m.name}(const uint8_t *p, size_t n, "
               f"tl_{m.name}_msg_t *m)")
    out.append("{")
    if m.array:
        a = m.array
        cf = m.field(a.count_field)
        coff = sum(f.type.size for f in m.fields[: m.fields.index(cf)])
        out.append(f"    if (n < {m.fixed_size}u) return TL_BAD_LENGTH;")
        out.append(f"    if ({_get(cf, coff)} > {a.max}u) return TL_BAD_VALUE;")
        out.append(f"    if (n != {m.fixed_size}u + (size_t){_get(cf, coff)} * {a.struct.size}u) "
                   "return TL_BAD_LENGTH;")
    else:
        out.append(f"    if (n != {m.fixed_size}u) return TL_BAD_LENGTH;")
    off = 0
    for f in m.fields:
        out.append(f"    m->{f.name} = {_get(f, off)};")
        off += f.type.size
    if m.array:
        a = m.array
        out.append("    {")
        out.append("        size_t i;")
        out.append(f"        for (i = 0; i < m->{a.count_field}; ++i) {{")
        out.append(f"            tl_{a.struct.name}_t *r = &m->{a.name}[i];")
        out.append(f"            const uint8_t *q = p + {off} + i * {a.struct.size}u;")
        roff = 0
        for f in a.struct.fields:
            out.append(f"            r->{f.name} = {_get(f, roff).replace('(p + ', '(q + ').replace('p[', 'q[')};")
            roff += f.type.size
        for f in a.struct.fields:
            if f.max is not None:
                out.append(f"            if (r->{f.name} > {f.max}u) return TL_BAD_VALUE;")
        out.append("        }")
        out.append("    }")
    out += _checks(m.fields, "m->", "TL_BAD_VALUE")
    out.append("    return TL_BAD_NONE;")
    out.append("}")
    out.append("")
    return out


def _print_block(spec: Spec) -> list[str]:
    """tl_print_msg: the canonical text form the Python tests compare against."""
    out = ["#ifdef TL_WITH_STDIO", "#include <inttypes.h>", "#include <stdio.h>", "",
           "/* One line per message, in the canonical form of firmware_link.vectors.canonical. */",
           "static inline void tl_print_msg(FILE *f, const tl_msg_t *m)", "{",
           "    switch (m->type) {"]
    for m in spec.messages:
        out.append(f"    case TL_MSG_{m.name.upper()}: {{")
        out.append(f"        const tl_{m.name}_msg_t *b = &m->u.{m.name};")
        out.append(f'        fprintf(f, "{m.name} seq=%u", (unsigned)m->seq);')
        for fld in m.fields:
            out.append("        " + _fprintf_field(fld, f"b->{fld.name}", fld.name))
        if m.array:
            a = m.array
            out.append('        fprintf(f, " %s=", "' + a.name + '");')
            out.append("        {")
            out.append("            size_t i;")
            out.append(f"            for (i = 0; i < b->{a.count_field}; ++i) {{")
            out.append(f"                const tl_{a.struct.name}_t *r = &b->{a.name}[i];")
            out.append('                if (i) fputc(\';\', f);')
            for k, fld in enumerate(a.struct.fields):
                if k:
                    out.append("                fputc(',', f);")
                out.append("                " + _fprintf_value(fld, f"r->{fld.name}"))
            out.append("            }")
            out.append("        }")
        out.append("        break;")
        out.append("    }")
    out += ["    default:", '        fprintf(f, "unknown type=%u", (unsigned)m->type);',
            "        break;", "    }", "}", "#endif /* TL_WITH_STDIO */", ""]
    return out


def _pri(fld: FieldSpec) -> str:
    """The inttypes.h macro that prints ``fld``'s C type."""
    kind = "PRIi" if fld.type.name.startswith("i") else "PRIu"
    return f"{kind}{fld.type.name[1:]}"


def _fprintf_field(fld: FieldSpec, expr: str, name: str) -> str:
    return f'fprintf(f, " {name}=%" {_pri(fld)}, ({fld.type.c_type}){expr});'


def _fprintf_value(fld: FieldSpec, expr: str) -> str:
    return f'fprintf(f, "%" {_pri(fld)}, ({fld.type.c_type}){expr});'


def _preamble(spec: Spec) -> list[str]:
    """The header's opening: guard, includes, sizes, and the parser's refusal reasons with their names."""
    o = [
        "/* tl_messages.h: tomato-edge link messages, C99.",
        " *",
        " * GENERATED by `python -m firmware_link.cgen` from firmware_link/messages.yaml.",
        " * Do not edit: change the spec and regenerate. All integers are little-endian",
        " * on the wire; the helpers below read and write bytes one at a time. */",
        "#ifndef TL_MESSAGES_H",
        "#define TL_MESSAGES_H",
        "",
        "#include <stddef.h>",
        "#include <stdint.h>",
        "",
        f"#define TL_PROTOCOL_VERSION {spec.protocol_version}u",
        f"#define TL_SCHEMA_HASH 0x{spec.schema_hash:08x}ul",
        f"#define TL_HEADER_SIZE {spec.header_size}u",
        "#define TL_CRC_SIZE 2u",
        f"#define TL_MAX_PAYLOAD {spec.max_payload}u",
        f"#define TL_MAX_RAW {spec.max_raw}u     /* header + payload + crc, before COBS */",
        f"#define TL_MAX_BLOCK {spec.max_block}u   /* COBS block between two 0x00 */",
        "#define TL_MAX_WIRE (TL_MAX_BLOCK + 2u) /* with both delimiters */",
        "",
        "/* Why the parser refused a block, in the order its checks run. */",
        "typedef enum {",
        "    TL_BAD_NONE = 0,",
    ]
    o += [f"    TL_BAD_{r.upper()} = {i + 1}," for i, r in enumerate(BAD_REASONS)]
    o += [f"    TL_BAD_COUNT = {len(BAD_REASONS) + 1}", "} tl_bad_reason_t;", ""]
    o += ["static inline const char *tl_bad_reason_name(tl_bad_reason_t r)", "{",
          "    switch (r) {", '    case TL_BAD_NONE: return "none";']
    o += [f'    case TL_BAD_{r.upper()}: return "{r}";' for r in BAD_REASONS]
    o += ['    default: return "?";', "    }", "}", ""]
    return o


def _enums_and_flags(spec: Spec) -> list[str]:
    """Each enum with its validity check, each flag set's bits, and the message type ids."""
    o: list[str] = []
    for name, values in spec.enums.items():
        o.append(f"/* {spec.enum_docs[name]} */")
        o.append("typedef enum {")
        o += [f"    TL_{name.upper()}_{k.upper()} = {v}," for k, v in values.items()]
        o.append(f"}} tl_{name}_t;")
        o.append(f"static inline int tl_{name}_valid(uint32_t v)")
        o.append("{")
        o.append("    switch (v) {")
        o += [f"    case {v}u:" for v in values.values()]
        o += ["        return 1;", "    default:", "        return 0;", "    }", "}", ""]
    for name, values in spec.flags.items():
        o.append(f"/* {spec.flag_docs[name]} */")
        o += [f"#define TL_{name.upper()}_{k.upper()} 0x{v:x}u" for k, v in values.items()]
        o.append("")
    o.append("typedef enum {")
    o += [f"    TL_MSG_{m.name.upper()} = 0x{m.type_id:02x}," for m in spec.messages]
    o += ["} tl_msg_type_t;", ""]
    return o


#: Little-endian byte helpers, and signed reads without implementation-defined conversions.
BYTE_HELPERS = [
    "static inline void tl_put_u16(uint8_t *p, uint16_t v)",
    "{ p[0] = (uint8_t)v; p[1] = (uint8_t)(v >> 8); }",
    "static inline void tl_put_u32(uint8_t *p, uint32_t v)",
    "{ tl_put_u16(p, (uint16_t)v); tl_put_u16(p + 2, (uint16_t)(v >> 16)); }",
    "static inline void tl_put_u64(uint8_t *p, uint64_t v)",
    "{ tl_put_u32(p, (uint32_t)v); tl_put_u32(p + 4, (uint32_t)(v >> 32)); }",
    "static inline uint16_t tl_get_u16(const uint8_t *p)",
    "{ return (uint16_t)(p[0] | ((uint16_t)p[1] << 8)); }",
    "static inline uint32_t tl_get_u32(const uint8_t *p)",
    "{ return (uint32_t)tl_get_u16(p) | ((uint32_t)tl_get_u16(p + 2) << 16); }",
    "static inline uint64_t tl_get_u64(const uint8_t *p)",
    "{ return (uint64_t)tl_get_u32(p) | ((uint64_t)tl_get_u32(p + 4) << 32); }",
    "/* Signed reads without implementation-defined conversions. */",
    "static inline int8_t tl_get_i8(const uint8_t *p)",
    "{ return p[0] <= 0x7Fu ? (int8_t)p[0] : (int8_t)(-(int)(0xFFu - p[0]) - 1); }",
    "static inline int16_t tl_get_i16(const uint8_t *p)",
    "{ uint16_t v = tl_get_u16(p); return v <= 0x7FFFu ? (int16_t)v"
    " : (int16_t)(-(int32_t)(0xFFFFu - v) - 1); }",
    "static inline int32_t tl_get_i32(const uint8_t *p)",
    "{ uint32_t v = tl_get_u32(p); return v <= 0x7FFFFFFFul ? (int32_t)v"
    " : (int32_t)(-(int32_t)(0xFFFFFFFFul - v) - 1); }",
    "static inline int64_t tl_get_i64(const uint8_t *p)",
    "{ uint64_t v = tl_get_u64(p); return v <= 0x7FFFFFFFFFFFFFFFull ? (int64_t)v"
    " : (int64_t)(-(int64_t)(0xFFFFFFFFFFFFFFFFull - v) - 1); }",
    "",
]


def _any_message(spec: Spec) -> list[str]:
    """The union of every message, and packing or unpacking any one by its type."""
    o = ["/* Any message, with its header fields. */", "typedef struct {",
         "    uint8_t type; /* tl_msg_type_t */", "    uint16_t seq;", "    union {"]
    o += [f"        tl_{m.name}_msg_t {m.name};" for m in spec.messages]
    o += ["    } u;", "} tl_msg_t;", ""]
    o += ["/* Payload of any message; 0 for an unknown type or a field out of limits. */",
          "static inline size_t tl_pack_any(const tl_msg_t *m, uint8_t *p)", "{",
          "    switch (m->type) {"]
    o += [f"    case TL_MSG_{m.name.upper()}: return tl_pack_{m.name}(&m->u.{m.name}, p);"
          for m in spec.messages]
    o += ["    default: return 0;", "    }", "}", ""]
    o += ["static inline tl_bad_reason_t tl_unpack_any(uint8_t type, const uint8_t *p, size_t n,",
          "                                            tl_msg_t *m)", "{", "    m->type = type;",
          "    switch (type) {"]
    o += [f"    case TL_MSG_{m.name.upper()}: return tl_unpack_{m.name}(p, n, &m->u.{m.name});"
          for m in spec.messages]
    o += ["    default: return TL_BAD_TYPE;", "    }", "}", ""]
    return o


def generate_header(spec: Spec | None = None) -> str:
    """Return the text of ``tl_messages.h`` for ``spec`` (default: the packaged one)."""
    spec = spec or load_spec()
    o = _preamble(spec) + _enums_and_flags(spec) + BYTE_HELPERS
    for s in spec.structs.values():
        o += _struct_block(s)
    for m in spec.messages:
        o += _message_block(m)
    o += _any_message(spec) + _print_block(spec)
    o += ["#endif /* TL_MESSAGES_H */", ""]
    return "\n".join(o)


def main(argv: list[str] | None = None) -> int:
    """Write or check the header; return the exit status."""
    parser = argparse.ArgumentParser(prog="python -m firmware_link.cgen", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--check", action="store_true", help="exit 1 if the header is stale")
    parser.add_argument("--output", type=Path, default=HEADER_PATH, help="header path")
    args = parser.parse_args(argv)
    text = generate_header()
    if args.check:
        current = args.output.read_text(encoding="utf-8") if args.output.exists() else ""
        if current != text:
            print(f"{args.output} is out of date: run python -m firmware_link.cgen",
                  file=sys.stderr)
            return 1
        return 0
    args.output.write_text(text, encoding="utf-8")
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
