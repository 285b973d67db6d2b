"""FastMLCA-YOLOv8 stem detectors (train-time) and the shipped artefacts.

Installed as ``tomato_edge_models``. Importing the package is cheap and needs no torch:
it offers the architecture names, YAML paths and the input-size rule. The torch layers
(C2f_Faster, MLCA) live in :mod:`tomato_edge_models.fastmlca`; importing that module also
registers them with ultralytics, which is what loading a trained checkpoint needs.
"""

from __future__ import annotations

import logging

# The repository directory is called "models"; imported under that name (a script run from
# the checkout root), the layers would be pickled as "models.fastmlca.MLCA" and no installed
# copy could load the checkpoint again. Refuse early rather than write such a file.
if __name__ != "tomato_edge_models":
    raise ImportError(
        f"import this package as 'tomato_edge_models', not {__name__!r} "
        "(install the checkout: pip install -e '.[train]')"
    )

from tomato_edge_models.archs import (  # noqa: E402
    ARCHS,
    MLCA_IMGSZ_MULTIPLE,
    YAML_DIR,
    arch_yaml,
    check_imgsz,
    imgsz_multiple,
)

logger = logging.getLogger(__name__)

__all__ = ["ARCHS", "MLCA_IMGSZ_MULTIPLE", "YAML_DIR", "arch_yaml", "check_imgsz", "imgsz_multiple"]
