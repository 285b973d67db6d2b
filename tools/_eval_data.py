"""Read a YOLO data set the way ultralytics does: data.yaml, split images, label files.

The evaluator and the quantiser's calibration read the same files ultralytics
trains on, without importing it: a ``data.yaml`` with ``path``, the splits
(``train``, ``val``, ``test``: a folder, an image-list ``.txt``, or a list of
those) and ``names``; one ``labels/.../<image>.txt`` per image, found by replacing
the last ``images`` folder of the image path with ``labels``. Each label row is
``class cx cy w h`` normalised to the image, or ``class x1 y1 x2 y2 ...`` for a
polygon, which becomes its bounding box (ultralytics' ``segments2boxes``).
"""

from __future__ import annotations

import logging
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from edge.errors import ConfigError

logger = logging.getLogger(__name__)

#: Image suffixes ultralytics loads (``ultralytics.data.utils.IMG_FORMATS``, less the
#: ones OpenCV cannot read on its own).
IMAGE_SUFFIXES = frozenset({".bmp", ".dng", ".jpeg", ".jpg", ".mpo", ".png", ".tif", ".tiff", ".webp", ".pfm"})


@dataclass(frozen=True)
class DataSet:
    """A parsed ``data.yaml``.

    Attributes
    ----------
    yaml_path : Path
    root : Path
        The folder split paths are relative to.
    names : list of str
        Class names by id.
    splits : dict
        Split name -> its entry in the YAML (str or list of str).
    """

    yaml_path: Path
    root: Path
    names: list[str]
    splits: dict

    def images(self, split: str) -> list[Path]:
        """Image files of ``split``, sorted.

        Raises
        ------
        ConfigError
            No such split in the YAML, a missing folder or list, or no images.
        """
        if split not in self.splits or not self.splits[split]:
            have = sorted(k for k, v in self.splits.items() if v)
            raise ConfigError(f"data set {self.yaml_path} has no {split!r} split (has {have})")
        entries = self.splits[split]
        entries = entries if isinstance(entries, list) else [entries]
        files: list[Path] = []
        for entry in entries:
            files.extend(_split_images(self._resolve(entry), split, self.yaml_path))
        files = sorted(set(files))
        if not files:
            raise ConfigError(f"split {split!r} of {self.yaml_path} holds no images "
                              f"(looked in {entries})")
        return files

    def _resolve(self, entry) -> Path:
        p = Path(str(entry)).expanduser()
        return p if p.is_absolute() else (self.root / p)


def _split_images(path: Path, split: str, yaml_path: Path) -> list[Path]:
    if path.is_dir():
        return [p for p in path.rglob("*") if p.suffix.lower() in IMAGE_SUFFIXES and p.is_file()]
    if path.is_file() and path.suffix == ".txt":
        out = []
        for line in path.read_text(encoding="utf-8").splitlines():
            line = line.strip()
            if not line:
                continue
            # ultralytics: "./x.jpg" is relative to the list's folder
            p = Path(line)
            out.append(p if p.is_absolute() else (path.parent / p).resolve())
        return [p for p in out if p.suffix.lower() in IMAGE_SUFFIXES]
    if path.is_file() and path.suffix.lower() in IMAGE_SUFFIXES:
        return [path]
    raise ConfigError(f"split {split!r} of {yaml_path}: {path} is neither a folder, an image list nor an image")


def load_data_yaml(path: str | Path) -> DataSet:
    """Parse a YOLO ``data.yaml``.

    Parameters
    ----------
    path : path

    Returns
    -------
    DataSet

    Raises
    ------
    ConfigError
        Missing or unreadable file, not a mapping, no ``names``, or no root folder.

    Notes
    -----
    The root is ``path:`` when it is absolute; a relative ``path:`` is tried
    against the current folder (as ultralytics does), then against the YAML's
    folder; without ``path:`` the root is the YAML's folder.
    """
    path = Path(path).expanduser()
    if not path.is_file():
        raise ConfigError(f"--data {str(path)!r}: no such file")
    try:
        d = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as e:
        raise ConfigError(f"--data {str(path)!r} is not readable YAML: {e}") from None
    if not isinstance(d, dict):
        raise ConfigError(f"--data {str(path)!r} must be a mapping with train, val and names")
    names = d.get("names")
    if isinstance(names, dict):
        try:
            names = [str(names[i]) for i in range(len(names))]
        except KeyError:
            raise ConfigError(f"--data {str(path)!r}: names must be numbered 0..{len(names) - 1}") from None
    elif isinstance(names, list):
        names = [str(n) for n in names]
    else:
        raise ConfigError(f"--data {str(path)!r} lacks names (class names by id)")
    root_entry = d.get("path")
    if root_entry:
        root = Path(str(root_entry)).expanduser()
        if not root.is_absolute():
            root = root.resolve() if root.exists() else (path.parent / root).resolve()
    else:
        root = path.parent.resolve()
    if not root.is_dir():
        raise ConfigError(f"--data {str(path)!r}: data set root {root} is not a folder")
    splits = {k: d.get(k) for k in ("train", "val", "test") if d.get(k)}
    return DataSet(yaml_path=path.resolve(), root=root, names=names, splits=splits)


def label_path(image: str | Path) -> Path:
    """The label file of an image: last ``images`` folder -> ``labels``, suffix -> .txt.

    Examples
    --------
    >>> str(label_path("/d/images/val/a.jpg"))
    '/d/labels/val/a.txt'
    """
    sa, sb = f"{os.sep}images{os.sep}", f"{os.sep}labels{os.sep}"
    s = str(image)
    if sa in s:
        s = sb.join(s.rsplit(sa, 1))
    return Path(s).with_suffix(".txt")


def read_labels(image: str | Path, nc: int) -> tuple[np.ndarray, np.ndarray]:
    """Classes and normalised (cx, cy, w, h) boxes of one image; empty when unlabelled.

    Parameters
    ----------
    image : path
        The image; its label file is :func:`label_path`.
    nc : int
        Number of classes; a label with another class is an error.

    Returns
    -------
    cls : ndarray, shape (M,), int64
    xywhn : ndarray, shape (M, 4), float64

    Raises
    ------
    ConfigError
        A malformed row or a class id outside 0..nc-1. Duplicate rows are dropped
        with a warning, as ultralytics does.
    """
    path = label_path(image)
    if not path.is_file():
        return np.zeros(0, np.int64), np.zeros((0, 4))
    rows = []
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        parts = line.split()
        if not parts:
            continue
        try:
            values = [float(v) for v in parts]
        except ValueError:
            raise ConfigError(f"label {path}:{n} is not numbers: {line!r}") from None
        if len(values) == 5:
            rows.append(values)
        elif len(values) >= 7 and len(values) % 2 == 1:  # polygon -> its bounding box
            xy = np.asarray(values[1:]).reshape(-1, 2)
            (x1, y1), (x2, y2) = xy.min(0), xy.max(0)
            rows.append([values[0], (x1 + x2) / 2, (y1 + y2) / 2, x2 - x1, y2 - y1])
        else:
            raise ConfigError(f"label {path}:{n} has {len(values)} values; expected 'class cx cy w h'")
    if not rows:
        return np.zeros(0, np.int64), np.zeros((0, 4))
    arr = np.asarray(rows, np.float64)
    unique = np.unique(arr, axis=0)
    if len(unique) < len(arr):
        logger.warning("label %s: %d duplicate rows dropped", path, len(arr) - len(unique))
        arr = unique
    cls = arr[:, 0]
    if np.any(cls != np.round(cls)) or np.any(cls < 0) or np.any(cls >= nc):
        raise ConfigError(f"label {path} has class ids {sorted(set(cls.tolist()))} but the data set "
                          f"has {nc} classes")
    return cls.astype(np.int64), arr[:, 1:5]


def xywhn_to_xyxy(xywhn: np.ndarray, width: int, height: int) -> np.ndarray:
    """Normalised centre boxes to [x1, y1, x2, y2] pixels of a ``width`` x ``height`` image.

    Examples
    --------
    >>> xywhn_to_xyxy(np.array([[0.5, 0.5, 0.5, 0.25]]), 200, 100).tolist()
    [[50.0, 37.5, 150.0, 62.5]]
    """
    out = np.empty_like(xywhn, dtype=np.float64)
    out[:, 0] = (xywhn[:, 0] - xywhn[:, 2] / 2) * width
    out[:, 1] = (xywhn[:, 1] - xywhn[:, 3] / 2) * height
    out[:, 2] = (xywhn[:, 0] + xywhn[:, 2] / 2) * width
    out[:, 3] = (xywhn[:, 1] + xywhn[:, 3] / 2) * height
    return out


def scene_labels(scene) -> tuple[np.ndarray, np.ndarray]:
    """Classes and normalised (cx, cy, w, h) boxes of a rendered scene's labelled stems.

    The same rows ``tomato-edge synth`` writes for the scene (class 0, ``stem``), so a
    condition's scenes can be scored without writing them out.

    Parameters
    ----------
    scene : edge.sim.scene.Scene

    Returns
    -------
    cls : ndarray, shape (M,), int64
    xywhn : ndarray, shape (M, 4), float64
    """
    intr = scene.frame.intrinsics
    w, h = intr.width_px, intr.height_px
    boxes = np.asarray([s.box_xyxy_px for s in scene.labelled], np.float64).reshape(-1, 4)
    xywhn = np.stack([(boxes[:, 0] + boxes[:, 2]) / 2 / w, (boxes[:, 1] + boxes[:, 3]) / 2 / h,
                      (boxes[:, 2] - boxes[:, 0]) / w, (boxes[:, 3] - boxes[:, 1]) / h], axis=1)
    return np.zeros(len(boxes), np.int64), xywhn
