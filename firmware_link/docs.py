"""Generated sections of ``firmware_link/README.md``.

The README holds three generated sections between markers::

    <!-- BEGIN GENERATED: messages -->  ...  <!-- END GENERATED: messages -->

``messages`` comes from ``messages.yaml``, ``register-map`` from
:data:`firmware_link.modbus_map.REGISTER_MAP`, ``config`` from the fields of
:class:`firmware_link.settings.LinkConfig`. ``python -m firmware_link.docs``
rewrites them; ``--check`` exits 1 if they are stale (the tests run it).
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

from .codec import SPEC
from .modbus_map import MAP_HASH, MAP_SIZE, MAX_READ_REGISTERS, READS_FOR_MAP, render_markdown
from .settings import LinkConfig

__all__ = ["README_PATH", "render_sections", "update_readme"]

README_PATH = Path(__file__).with_name("README.md")
_SECTION_RE = re.compile(
    r"(<!-- BEGIN GENERATED: (?P<name>[a-z-]+) -->\n)(?P<body>.*?)(<!-- END GENERATED: (?P=name) -->)",
    re.S,
)


def _messages() -> str:
    lines = [
        f"Protocol version {SPEC.protocol_version}, schema hash `0x{SPEC.schema_hash:08x}`. "
        f"Largest frame: {SPEC.max_raw} bytes raw, {SPEC.max_block + 2} on the wire.",
        "",
        "| Id | Message | Direction | Payload (little-endian) | Bytes |",
        "|---:|---------|-----------|-------------------------|------:|",
    ]
    for m in SPEC.messages:
        fields = ", ".join(f"`{f.name}` {f.type.name}" for f in m.fields)
        if m.array:
            rec = ", ".join(f"`{f.name}` {f.type.name}" for f in m.array.struct.fields)
            fields += f", then `{m.array.count_field}` x {m.array.struct.name} ({rec})"
        size = str(m.fixed_size) if not m.array else f"{m.fixed_size}..{m.max_size}"
        direction = {"both": "both", "to_controller": "appliance -> controller",
                     "to_appliance": "controller -> appliance"}[m.direction]
        lines.append(f"| 0x{m.type_id:02x} | {m.name.upper()} | {direction} | {fields} | {size} |")
    lines.append("")
    for name, values in SPEC.enums.items():
        vals = ", ".join(f"{v} `{k}`" for k, v in values.items())
        lines.append(f"- enum `{name}`: {vals}")
    for name, values in SPEC.flags.items():
        vals = ", ".join(f"0x{v:x} `{k}`" for k, v in values.items())
        lines.append(f"- flags `{name}`: {vals}")
    return "\n".join(lines)


def _register_map() -> str:
    reads = ("one FC03/FC04 request reads it all" if READS_FOR_MAP == 1
             else f"{READS_FOR_MAP} FC03/FC04 requests read it all")
    return (f"{MAP_SIZE} registers, map hash `0x{MAP_HASH:08x}`; {reads} (at most "
            f"{MAX_READ_REGISTERS} registers each).\n\n" + render_markdown())


def _config() -> str:
    lines = ["| Field | Default | Meaning |", "|-------|---------|---------|"]
    for name, field in LinkConfig.model_fields.items():
        lines.append(f"| `{name}` | `{field.default!r}` | {field.description} |")
    return "\n".join(lines)


def render_sections() -> dict[str, str]:
    """Return the generated Markdown of each section, keyed by section name."""
    return {"messages": _messages(), "register-map": _register_map(), "config": _config()}


def update_readme(text: str) -> str:
    """Return ``text`` with every generated section replaced by its current form.

    Raises
    ------
    ValueError
        If a section's markers are missing.
    """
    sections = render_sections()
    found = {m.group("name") for m in _SECTION_RE.finditer(text)}
    missing = set(sections) - found
    if missing:
        raise ValueError(f"README lacks generated sections {sorted(missing)}")

    def repl(m: re.Match[str]) -> str:
        body = sections.get(m.group("name"))
        if body is None:
            return m.group(0)
        return f"{m.group(1)}{body}\n{m.group(4)}"

    return _SECTION_RE.sub(repl, text)


def main(argv: list[str] | None = None) -> int:
    """Rewrite (or ``--check``) the README's generated sections."""
    parser = argparse.ArgumentParser(prog="python -m firmware_link.docs")
    parser.add_argument("--check", action="store_true", help="exit 1 if the README is stale")
    args = parser.parse_args(argv)
    text = README_PATH.read_text(encoding="utf-8")
    new = update_readme(text)
    if args.check:
        if new != text:
            print(f"{README_PATH} is stale: run python -m firmware_link.docs", file=sys.stderr)
            return 1
        return 0
    README_PATH.write_text(new, encoding="utf-8")
    print(f"wrote {README_PATH}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
