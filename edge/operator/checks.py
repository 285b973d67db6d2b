"""The checks of ``tomato-edge doctor``: one function per part the appliance needs.

Each check looks at what the config names (a synthetic camera needs no D455, link
``none`` needs no serial port) and returns :class:`Check` rows: a status, what was
found, and, for anything short of a pass, what to do. A check never raises for what
it finds: a missing camera or a corrupt model is a FAIL row, so one run reports
every problem at once. Each failure carries the exit status of the error family
the service would raise for it (:data:`edge.errors.EXIT_STATUS`), so the doctor's
exit status says the same as the service's would.
"""

from __future__ import annotations

import importlib
import logging
import os
import shutil
import stat
from dataclasses import dataclass
from pathlib import Path

from edge.config import AppConfig
from edge.errors import (
    EX_CONFIG,
    EX_IOERR,
    EX_UNAVAILABLE,
    CameraError,
    ConfigError,
    DependencyError,
    TomatoEdgeError,
    exit_status_of,
)
from firmware_link.errors import LinkError

logger = logging.getLogger(__name__)

PASS, WARN, FAIL, SKIP, INFO = "PASS", "WARN", "FAIL", "SKIP", "INFO"
D455_USB_ID = "8086:0b5c"
#: Bytes per pixel of the streams a recording holds: colour bgr8, depth z16.
_BYTES_PER_PX = {"colour": 3, "depth": 2}


@dataclass(frozen=True)
class Check:
    """One row of the doctor's table."""

    name: str
    status: str
    detail: str
    advice: str = ""
    exit_status: int = 0   # for a FAIL: the status of its error family

    def as_dict(self) -> dict:
        return {"name": self.name, "status": self.status, "detail": self.detail, "advice": self.advice}


def _fail(name: str, detail: str, advice: str, family: type[BaseException]) -> Check:
    return Check(name, FAIL, detail, advice, exit_status_of(family("")) or 1)


# -- camera ---------------------------------------------------------------------------------------

_CAMERA_ADVICE = (f"plug the D455 into a USB 3 port (blue, or marked SS) with a USB 3 cable; `lsusb | grep "
                  f"{D455_USB_ID}` must list it; install systemd/99-tomato-edge.rules and put the user in "
                  "plugdev; unplug and replug after installing the rules")


def usb_check(usb_type: str | None, width_px: int, height_px: int, fps: int) -> Check:
    """Whether the USB link the camera reports carries the configured colour stream.

    USB 2 carries the D455's colour stream only at low sizes or rates; the
    appliance's 1280x720 at 30 fps (with depth) needs USB 3.

    Examples
    --------
    >>> usb_check("3.2", 1280, 720, 30).status, usb_check("2.1", 1280, 720, 30).status
    ('PASS', 'FAIL')
    """
    if not usb_type:
        return Check("camera USB", WARN, "the camera does not report its USB type",
                     "make sure it is on a USB 3 port and cable")
    try:
        major = int(usb_type.split(".")[0])
    except ValueError:
        return Check("camera USB", WARN, f"USB type {usb_type!r} not understood", "check it is USB 3")
    if major >= 3:
        return Check("camera USB", PASS, f"USB {usb_type}")
    # Above 640x480 at 30 fps the colour stream and depth together do not fit USB 2.
    if width_px * height_px * fps > 640 * 480 * 30:
        return _fail("camera USB", f"USB {usb_type}: too slow for colour {width_px}x{height_px} at {fps} fps "
                     "with depth", "move the camera to a USB 3 port with a USB 3 cable (no USB 2 hub or "
                     "extension); USB 2 needs a smaller camera.width_px/height_px or fps", CameraError)
    return Check("camera USB", WARN, f"USB {usb_type}: enough for {width_px}x{height_px} at {fps} fps",
                 "a USB 3 port is needed for 1280x720 at 30 fps")


def _version(text: str) -> tuple[int, ...]:
    return tuple(int(p) for p in text.split(".") if p.isdigit())


def firmware_check(firmware: str | None, recommended: str | None) -> Check:
    """The firmware against librealsense's recommended version for the device.

    Examples
    --------
    >>> firmware_check("5.16.0.1", "5.16.0.1").status, firmware_check("5.12.7.100", "5.16.0.1").status
    ('PASS', 'WARN')
    """
    if not firmware:
        return Check("camera firmware", WARN, "the camera does not report its firmware version",
                     "read it with rs-enumerate-devices")
    if recommended and _version(firmware) < _version(recommended):
        return Check("camera firmware", WARN, f"firmware {firmware}, older than the recommended {recommended}",
                     "update it with rs-fw-update (Intel's firmware image for this librealsense) before "
                     "the season, not during it")
    extra = f" (recommended {recommended})" if recommended else ""
    return Check("camera firmware", PASS, f"firmware {firmware}{extra}")


def camera_checks(cfg: AppConfig, rs=None) -> list[Check]:
    """The camera the config names: presence, firmware and USB speed of a D455, or a recording."""
    cam = cfg.camera
    if cam.source == "synthetic":
        return [Check("camera", PASS, "not used (camera.source synthetic)")]
    try:
        if rs is None:
            from edge.camera.rsframes import import_rs

            rs = import_rs()
    except CameraError as e:
        return [_fail("camera", str(e), "install the appliance extra", DependencyError)]
    if cam.source == "playback":
        from edge.camera.playback import check_recording_path

        try:
            path = check_recording_path(cam.playback_path)
        except CameraError as e:
            return [_fail("camera", str(e), "set camera.playback_path to a .db3 or .bag recording", CameraError)]
        return [Check("camera", PASS, f"recording {path} ({path.stat().st_size} bytes)")]
    return _realsense_checks(cfg, rs)


def _realsense_checks(cfg: AppConfig, rs) -> list[Check]:
    cam = cfg.camera
    try:
        devices = list(rs.context().query_devices())
    except RuntimeError as e:
        return [_fail("camera", f"librealsense cannot list devices ({e})", _CAMERA_ADVICE, CameraError)]
    found = [(d.get_info(rs.camera_info.serial_number), d.get_info(rs.camera_info.name), d) for d in devices]
    if not found:
        return [_fail("camera", "no RealSense device found", _CAMERA_ADVICE, CameraError),
                Check("camera firmware", SKIP, "no camera"), Check("camera USB", SKIP, "no camera")]
    chosen = next((f for f in found if cam.serial in (None, f[0])), None)
    if chosen is None:
        listed = ", ".join(f"{n} {s}" for s, n, _ in found)
        return [_fail("camera", f"camera.serial {cam.serial} not found; attached: {listed}",
                      "set camera.serial to one of those, or unset it to take the first", CameraError)]
    serial, name, dev = chosen

    def info(key: str) -> str | None:
        field = getattr(rs.camera_info, key, None)
        return dev.get_info(field) if field is not None and dev.supports(field) else None

    rows = [Check("camera", PASS, f"{name} serial {serial}" + (f" ({len(found)} attached)" if len(found) > 1 else ""))]
    if "D455" not in name:
        rows[0] = Check("camera", WARN, f"{name} serial {serial}: not a D455",
                        "the picking path's depth window and the docs assume a D455")
    rows.append(firmware_check(info("firmware_version"), info("recommended_firmware_version")))
    rows.append(usb_check(info("usb_type_descriptor"), cam.width_px, cam.height_px, cam.fps))
    return rows


# -- serial port -----------------------------------------------------------------------------------

def serial_check(cfg: AppConfig) -> Check:
    """The arm's serial port: there, a character device, readable and writable by this user."""
    link = cfg.link
    if link.protocol == "none":
        return Check("serial port", SKIP, "not used (link.protocol none)")
    port = Path(link.port)
    if not port.exists():
        dangling = port.is_symlink()
        what = f"{port} is a link to {os.readlink(port)}, which is gone" if dangling else f"{port} does not exist"
        advice = ("plug in the arm's USB serial adapter; for /dev/tomato-arm install systemd/99-tomato-edge.rules "
                  "with the adapter's ids (install.sh --arm-usb VID:PID[:SERIAL]) and check "
                  "`udevadm info --name=/dev/ttyUSB0`; or set link.port")
        return _fail("serial port", what, advice, LinkError)
    st = port.stat()
    if not stat.S_ISCHR(st.st_mode):
        return _fail("serial port", f"{port} is not a character device", "set link.port to the serial device",
                     LinkError)
    if not os.access(port, os.R_OK | os.W_OK):
        return _fail("serial port", f"{port} is not readable and writable by this user (mode "
                     f"{stat.filemode(st.st_mode)}, group id {st.st_gid})",
                     "add the service user to the port's group (usually dialout: usermod -aG dialout USER, "
                     "then log in again), or fix MODE/GROUP in the udev rule", LinkError)
    resolved = port.resolve()
    return Check("serial port", PASS, f"{port}" + (f" -> {resolved}" if resolved != port else "")
                 + f", {link.protocol} at {link.baud} baud")


# -- model and runtime -----------------------------------------------------------------------------

def model_check(cfg: AppConfig) -> list[Check]:
    """The detector, built as the service builds it: artefact, card, runtime, warm-up."""
    det = cfg.detector
    if det.backend == "oracle":
        if cfg.camera.source == "synthetic":
            return [Check("model", PASS, "not used (detector.backend oracle: the synthetic camera's true boxes)")]
        return [_fail("model", f"detector.backend oracle with camera.source {cfg.camera.source}",
                      "the oracle has no boxes for a real camera: set detector.backend to openvino or onnxruntime",
                      ConfigError)]
    from edge.detect.registry import build_detector

    try:
        detector = build_detector(det.model_copy(update={"warmup_runs": 1}))
    except TomatoEdgeError as e:
        return [Check("model", FAIL, f"{type(e).__name__}: {e}", _model_advice(e), exit_status_of(e) or 1)]
    card = getattr(detector, "card", None)
    source = Path(getattr(detector, "source", "") or "?").name
    detail = f"{source} ({det.backend})"
    if card is not None:
        detail += f", card {card.name} {card.precision} input {card.describe_input()} classes {card.class_names}"
    engine = getattr(getattr(detector, "engine", None), "name", None)
    if engine:
        detail += f", runs on {engine}"
    return [Check("model", PASS, detail)]


def _model_advice(e: BaseException) -> str:
    if isinstance(e, DependencyError):
        return 'install the runtime: pip install "tomato-edge[appliance]"'
    if isinstance(e, ConfigError):
        return ("check detector.model_path and that the artefact, its .bin and its .card.json were copied "
                "together (sha256 in the card); reinstall the shipped model or export it again")
    return "the artefact is damaged or not a stem detector: copy it again or export it again"


def picking_models_check(cfg: AppConfig) -> Check:
    """The picking path's own models (stem map or stem ranker), loaded and run once."""
    pk = cfg.picking
    names = [n for n in (f"stem_map {pk.stem_map}" if pk.stem_map else None,
                         f"stem_ranker {pk.stem_ranker}" if pk.stem_map is None and pk.stem_ranker else None) if n]
    if not names:
        return Check("picking models", PASS, "not used (K-means with the shape score)")
    from edge.picking import warm_up

    try:
        warm_up(pk.feature_space, stem_map=pk.stem_map,
                stem_ranker=pk.stem_ranker if pk.stem_map is None else None)
    except TomatoEdgeError as e:
        return Check("picking models", FAIL, f"{type(e).__name__}: {e}", _model_advice(e), exit_status_of(e) or 1)
    return Check("picking models", PASS, ", ".join(names))


def runtime_checks(cfg: AppConfig) -> list[Check]:
    """Versions of the inference runtimes, and the OpenVINO devices against detector.device."""
    rows = []
    for module in ("onnxruntime", "openvino"):
        try:
            version = importlib.import_module(module).__version__
        except ImportError:
            needed = cfg.detector.backend == module
            rows.append(Check(f"runtime {module}", FAIL if needed else INFO, "not installed",
                              'pip install "tomato-edge[appliance]"' if needed else "",
                              EX_UNAVAILABLE if needed else 0))
            continue
        rows.append(Check(f"runtime {module}", PASS, version))
    if any(r.name == "runtime openvino" and r.status == PASS for r in rows):
        rows.append(openvino_devices_check(cfg))
    return rows


def openvino_devices_check(cfg: AppConfig, available: list[str] | None = None) -> Check:
    """``openvino.Core().available_devices`` against ``detector.device`` (for that backend).

    Examples
    --------
    >>> from edge.config import parse_config
    >>> cfg = parse_config({"detector": {"device": "GPU"}})
    >>> openvino_devices_check(cfg, ["CPU", "GPU.0"]).status, openvino_devices_check(cfg, ["CPU"]).status
    ('PASS', 'FAIL')
    """
    if available is None:
        import openvino as ov

        available = list(ov.Core().available_devices)
    wanted = cfg.detector.device.upper()
    listed = ", ".join(available) or "none"
    if cfg.detector.backend != "openvino":
        return Check("openvino devices", INFO, f"{listed} (detector.backend is {cfg.detector.backend})")
    virtual = wanted.split(":")[0] in ("AUTO", "MULTI", "HETERO")
    if virtual and available or any(d == wanted or d.startswith(wanted + ".") for d in available):
        return Check("openvino devices", PASS, f"{listed}; detector.device {cfg.detector.device}")
    return _fail("openvino devices", f"detector.device {cfg.detector.device} is not among {listed}",
                 "set detector.device to one listed (CPU always is); for GPU or NPU install Intel's compute "
                 "runtime or NPU driver and put the user in the render group", ConfigError)


# -- service environment, disk, config -------------------------------------------------------------

def watchdog_check(environ=None) -> Check:
    """NOTIFY_SOCKET and WATCHDOG_USEC: required under systemd (INVOCATION_ID set), else informational."""
    env = os.environ if environ is None else environ
    under_systemd = bool(env.get("INVOCATION_ID"))
    sock, usec = env.get("NOTIFY_SOCKET"), env.get("WATCHDOG_USEC")
    if usec is not None and not usec.isdigit():
        return _fail("watchdog", f"WATCHDOG_USEC={usec!r} is not a whole number of microseconds",
                     "set WatchdogSec= in the unit (systemd sets the variable)", ConfigError)
    if not under_systemd:
        found = f"NOTIFY_SOCKET {'set' if sock else 'unset'}, WATCHDOG_USEC {usec or 'unset'}"
        return Check("watchdog", INFO, f"not under systemd ({found}); the service's unit sets both "
                     "(Type=notify, WatchdogSec=)")
    if not sock:
        return _fail("watchdog", "under systemd but NOTIFY_SOCKET is unset",
                     "the unit needs Type=notify (systemd/tomato-edge.service)", ConfigError)
    if not usec:
        return Check("watchdog", WARN, f"NOTIFY_SOCKET {sock}, but no WATCHDOG_USEC: a hung loop is not restarted",
                     "set WatchdogSec= in the unit (systemd/tomato-edge.service has 10s)")
    return Check("watchdog", PASS, f"NOTIFY_SOCKET {sock}, watchdog {int(usec) / 1e6:g} s")


def recording_rate_bytes_s(cfg: AppConfig) -> float:
    """Bytes per second a recording of the configured streams takes, uncompressed."""
    c = cfg.camera
    per_frame = (c.width_px * c.height_px * _BYTES_PER_PX["colour"]
                 + c.depth_width_px * c.depth_height_px * _BYTES_PER_PX["depth"])
    return per_frame * c.fps


def disk_check(cfg: AppConfig, folder: str | Path, min_free_gb: float) -> Check:
    """Free space where recordings go, against a threshold and in minutes of recording."""
    path = Path(folder)
    probe = path
    while not probe.exists() and probe != probe.parent:
        probe = probe.parent
    try:
        free = shutil.disk_usage(probe).free
    except OSError as e:
        return _fail("disk", f"cannot read the free space of {path}: {e.strerror}",
                     "check the recordings folder (--recordings)", CameraError)
    minutes = free / recording_rate_bytes_s(cfg) / 60.0
    detail = (f"{free / 1e9:.1f} GB free at {probe} (about {minutes:.0f} min of recording at "
              f"{cfg.camera.width_px}x{cfg.camera.height_px} colour and "
              f"{cfg.camera.depth_width_px}x{cfg.camera.depth_height_px} depth, {cfg.camera.fps} fps)")
    if free < min_free_gb * 1e9:
        return Check("disk", FAIL, detail, f"free space below {min_free_gb:g} GB: move old recordings off the "
                     "appliance, or record to another disk (--recordings)", EX_IOERR)
    return Check("disk", PASS, detail)


def config_checks(cfg: AppConfig | None, source: str, error: BaseException | None) -> list[Check]:
    """The config's own state: valid, and calibrated (a T_base_cam that is not the identity)."""
    if error is not None:
        return [Check("config", FAIL, f"{source}: {error}", "fix the field it names "
                      "(tomato-edge config --check FILE; tomato-edge config --reference)", EX_CONFIG)]
    rows = [Check("config", PASS, f"{source}: valid")]
    identity = all(cfg.geometry.T_base_cam[i][j] == (1.0 if i == j else 0.0) for i in range(4) for j in range(4))
    if identity:
        rows.append(Check("hand-eye", WARN, "geometry.T_base_cam is the identity: not calibrated",
                          "tomato-edge calibrate extrinsic --pairs FILE --write CONFIG (docs/calibration.md)"))
    else:
        rows.append(Check("hand-eye", PASS, "geometry.T_base_cam set"))
    return rows
