"""The C reference builds for a microcontroller and needs nothing but its BSP.

Cross-compiled with arm-none-eabi-gcc at the flags a firmware build uses, for a
Cortex-M4 (hardware divide, Thumb-2) and a Cortex-M0+ (neither). The codec must
hold no data or bss (the parser state is the caller's), and the codec and the
example loop together may call only the functions of ``tl_bsp.h`` and
memset/memcpy. The sizes are printed (``pytest -s``) for the README.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

C_DIR = Path(__file__).resolve().parents[2] / "firmware_link" / "c"
MCU_FLAGS = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-Os", "-mthumb"]
CPUS = ["cortex-m4", "cortex-m0plus"]
# libgcc's Thumb-1 switch-table helpers: GCC emits them for a switch on an M0+;
# they are part of the compiler, linked into every Thumb-1 image, not a library.
_COMPILER_HELPERS = re.compile(r"__gnu_thumb1_case_[a-z]+")

pytestmark = pytest.mark.skipif(
    shutil.which("arm-none-eabi-gcc") is None,
    reason="arm-none-eabi-gcc is not installed (apt-get install gcc-arm-none-eabi "
    "libnewlib-arm-none-eabi); CI installs it",
)


def _run(cmd: list[str]) -> str:
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    if proc.returncode != 0:
        pytest.fail(f"{' '.join(cmd)} failed:\n{proc.stderr}")
    return proc.stdout


def _bsp_functions() -> set[str]:
    text = (C_DIR / "tl_bsp.h").read_text(encoding="utf-8")
    return set(re.findall(r"\b(bsp_[a-z_]+)\s*\(", text))


def _compile(cpu: str, source: str, out_dir: Path) -> Path:
    obj = out_dir / f"{Path(source).stem}_{cpu}.o"
    _run(["arm-none-eabi-gcc", *MCU_FLAGS, f"-mcpu={cpu}", "-c", str(C_DIR / source),
          "-o", str(obj)])
    return obj


def _sizes(obj: Path) -> tuple[int, int, int]:
    line = _run(["arm-none-eabi-size", str(obj)]).splitlines()[1]
    text, data, bss = (int(v) for v in line.split()[:3])
    return text, data, bss


@pytest.mark.parametrize("cpu", CPUS)
def test_codec_and_example_loop_build_for_the_mcu(cpu: str, tmp_path: Path) -> None:
    codec = _compile(cpu, "tl_frame.c", tmp_path)
    loop = _compile(cpu, "tl_example_main.c", tmp_path)
    combined = tmp_path / f"tl_{cpu}.o"  # one relocatable object: what is still external
    _run(["arm-none-eabi-ld", "-r", "-o", str(combined), str(codec), str(loop)])
    undefined = set(_run(["arm-none-eabi-nm", "-u", "--format=just-symbols",
                          str(combined)]).split())
    allowed = _bsp_functions() | {"memset", "memcpy"}
    extra = {s for s in undefined - allowed if not _COMPILER_HELPERS.fullmatch(s)}
    assert not extra, f"{cpu}: the C reference needs {sorted(extra)} beyond its BSP"
    assert {"bsp_uart_read", "bsp_uart_write"} <= undefined  # the check sees the BSP calls

    codec_size, loop_size = _sizes(codec), _sizes(loop)
    print(f"\n{cpu}: tl_frame.o text/data/bss {codec_size}, "
          f"tl_example_main.o text/data/bss {loop_size}")
    assert codec_size[1:] == (0, 0), f"{cpu}: the codec holds data/bss {codec_size[1:]}"
    # A budget, not a benchmark: the codec must stay small enough for an M0+ part.
    assert codec_size[0] < 2048 and loop_size[0] < 1024, (codec_size, loop_size)
