"""The YOLOv8 detector: shared pre- and postprocessing around any inference engine.

Every runtime backend builds an :class:`~edge.detect.protocol.InferenceEngine` and
hands it to :func:`open_yolo_detector`, which does what all of them share: find the
artefact, check it against its card and the config, warm up, and check the output.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from pathlib import Path

import numpy as np

from edge.detect.card import ModelCard, check_card_against_config, expected_anchors, load_card
from edge.detect.colour import SIM_BALANCE_BGR, balance_target, normalisation_name
from edge.detect.flip import fuse_mirrored, mirror_input, mirror_order
from edge.detect.postprocess import postprocess
from edge.detect.preprocess import InputWriter, LetterboxGeometry
from edge.detect.protocol import InferenceEngine
from edge.detect.settings import DetectorConfig
from edge.detect.shipped import resolve_model_path
from edge.errors import ModelConfigError, ModelError
from edge.types import Detections

logger = logging.getLogger(__name__)

#: Builds the engine of one backend: (artefact, its card, config) -> engine.
EngineOpener = Callable[[Path, ModelCard, DetectorConfig], InferenceEngine]


class YoloDetector:
    """A :class:`~edge.detect.protocol.Detector` for exported YOLOv8 heads.

    Parameters
    ----------
    engine : InferenceEngine
        The compiled network; its ``input`` buffer is filled in place per frame.
    card : ModelCard
        The artefact's card (input size, classes, padding value).
    config : DetectorConfig
        Thresholds and warm-up runs.
    source : path, optional
        The artefact, for messages.
    balance_bgr : three floats, optional
        Grey-world target of the frames (:func:`input_balance`); None: plain ``x/255``.

    Notes
    -----
    ``detect`` is ``postprocess(infer(), preprocess(bgr))``; the three stages are
    public so that a benchmark can time them apart. With ``config.test_time_flip``
    ``infer`` runs the network twice, on the input and on its mirror image, and
    fuses the outputs (:mod:`edge.detect.flip`). The constructor warms up, so
    the first frame is not slow (the service reports ready only afterwards), and
    checks the real output layout against the card.
    """

    def __init__(self, engine: InferenceEngine, card: ModelCard, config: DetectorConfig, *,
                 source: str | Path = "", balance_bgr: tuple[float, float, float] | None = None) -> None:
        self.engine = engine
        self.card = card
        self.config = config
        self.source = str(source)
        self.input_hw = card.network_hw
        self.nc = len(card.class_names)
        if tuple(engine.input.shape) != (1, 3, *self.input_hw):
            raise ModelError(f"engine input {engine.input.shape} does not match card input "
                             f"{card.describe_input()}")
        #: What the frames get before the network, as a card names it (``x/255`` or a grey-world balance).
        self.input_normalisation = normalisation_name(balance_bgr)
        self._writer = InputWriter(engine.input, pad_value=card.letterbox_pad_value, balance_bgr=balance_bgr)
        self._expected_out = (1, 4 + self.nc, expected_anchors(self.input_hw, card.strides))
        self._mirror = mirror_order(self.input_hw, card.strides) if config.test_time_flip else None
        self._warm_up(config.warmup_runs)

    def _warm_up(self, runs: int) -> None:
        grey = np.full((*self.input_hw, 3), self.card.letterbox_pad_value, np.uint8)
        self._writer.write(grey)
        # At least one run: it is also the check of the real output layout.
        for _ in range(max(1, runs)):
            raw = self.engine.run()
        if not isinstance(raw, np.ndarray) or raw.dtype != np.float32:
            raise ModelError(f"model {self.source} gives {getattr(raw, 'dtype', type(raw))} output, "
                             f"expected float32")
        if tuple(raw.shape) != self._expected_out:
            raise ModelError(f"model {self.source} output is {tuple(raw.shape)}, expected "
                             f"{self._expected_out} from its card (input {self.card.describe_input()}, "
                             f"{self.nc} classes, strides {self.card.strides})")
        if not np.all(np.isfinite(raw)):
            raise ModelError(f"model {self.source} gives non-finite outputs on a grey frame: "
                             f"corrupt weights")
        logger.info("detector ready: %s on %s, input %s, %d classes, normalisation %s, %d warm-up runs",
                    Path(self.source).name, self.engine.name, self.card.describe_input(), self.nc,
                    self.input_normalisation, runs)

    def preprocess(self, bgr: np.ndarray) -> LetterboxGeometry:
        """Letterbox ``bgr`` into the engine's input buffer."""
        return self._writer.write(bgr)

    def infer(self) -> np.ndarray:
        """Run the network on the input buffer; the raw (1, 4 + nc, A) output.

        With ``test_time_flip``, the mean of the runs on the buffer and on its mirror
        image (:func:`~edge.detect.flip.fuse_mirrored`); the buffer is left as it was.
        """
        raw = self.engine.run()
        if self._mirror is None:
            return raw
        raw = np.array(raw, copy=True)   # an engine may hand out the same output buffer each run
        mirror_input(self.engine.input)
        try:
            mirrored = self.engine.run()
        finally:
            mirror_input(self.engine.input)
        return fuse_mirrored(raw, mirrored, self._mirror, self.input_hw[1])

    def postprocess(self, raw: np.ndarray, geometry: LetterboxGeometry) -> Detections:
        """Decode, NMS (and box voting, where configured) and rescale ``raw`` to the frame of ``geometry``."""
        cfg = self.config
        return postprocess(raw, geometry, conf_threshold=cfg.conf_threshold, iou_threshold=cfg.iou_threshold,
                           max_det=cfg.max_detections, nc=self.nc, merge_iou=cfg.box_merge_iou)

    def detect(self, bgr: np.ndarray) -> Detections:
        """Detect stems in one BGR (H, W, 3) uint8 frame; boxes in its pixels."""
        geometry = self.preprocess(bgr)
        return self.postprocess(self.infer(), geometry)


def open_yolo_detector(config: DetectorConfig, open_engine: EngineOpener,
                       default_models: dict[str, str]) -> YoloDetector:
    """Resolve, check and open the artefact a config names, then warm up.

    Parameters
    ----------
    config : DetectorConfig
    open_engine : callable
        The backend's engine builder.
    default_models : dict
        The backend's shipped file name per precision.

    Raises
    ------
    ModelConfigError
        Missing artefact or card; hash mismatch or an edited card; a card whose
        precision, input size or classes are not the config's.
    ModelError
        A normalisation this code does not implement; layout mismatch; corrupt
        file; runtime failure.
    """
    path = resolve_model_path(config, default_models)
    card = load_card(path)
    if config.model_path is None and card.precision != config.precision:
        # The file was picked by detector.precision, so the config is what to fix.
        raise ModelConfigError(f"shipped model {path.name} has a {card.precision} card but "
                               f"detector.precision is {config.precision}")
    balance = input_balance(card, config, source=path)
    check_card_against_config(card, config, source=path)
    engine = open_engine(path, card, config)
    return YoloDetector(engine, card, config, source=path, balance_bgr=balance)


def input_balance(card: ModelCard, config: DetectorConfig, *, source: str | Path) -> tuple[float, float, float] | None:
    """The grey-world target the frames get (None: plain ``x/255``), from the card and ``colour_balance``.

    ``model`` follows the card; ``grey_world`` balances the frames of a model trained on
    plain ones to the simulator's balance (a balanced model keeps its own target);
    ``none`` feeds plain frames, to a balanced model too (with a warning: it was not
    trained on them).

    Raises
    ------
    ModelError
        A normalisation this code does not implement.
    """
    try:
        target = balance_target(card.normalisation, source=f"model card of {source}")
    except ValueError as e:
        raise ModelError(str(e)) from None
    mode = config.colour_balance
    if mode == "none" and target is not None:
        logger.warning("detector.colour_balance none: %s was trained on grey-world balanced frames (%s)",
                       Path(source).name, card.normalisation)
        return None
    if mode == "grey_world" and target is None:
        return SIM_BALANCE_BGR
    return target
