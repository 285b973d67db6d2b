"""``tomato-edge bench picking``: per-ROI time of the lean picking path against the reference.

Both paths run the same steps on the same ROIs (ground-truth boxes of synthetic
scenes), one detection at a time, on one core (the BLAS and OpenMP thread pools are
limited to one thread before NumPy loads):

* **lean**: :func:`edge.picking.pick_one` as the appliance runs it (by default the
  stem map, LUT Zhang-Suen); where that is the stem map, the lean K-means path
  (``picking.stem_map: null``: K-means and silhouette on a pixel sample, the stem
  ranker) is timed too, as ``kmeans_ms_*``, with ``lean_over_kmeans_p50`` the
  median ratio of the two per ROI;
* **reference**: the same function with the segmentation done as the paper's code
  does it, scikit-learn ``KMeans(init="k-means++", n_init=10)`` and
  ``silhouette_score`` on *every* pixel of the ROI for each k, and the thinning by
  ``skimage.morphology.skeletonize(method="zhang")``; the stem's piece is chosen
  as the config says (the ranker by default) on both K-means paths.

Each ROI is timed ``--repeat`` times per path and its best time is kept (the
machine's other load only ever adds time); p50 and p95 are over the ROIs. The JSON
also says how often the two K-means paths chose the same k and the IoU of their
stem masks, and where the lean path's time goes (``lean_steps_ms_p50``: the ROI and
the stem's mask, thinning and point, depth and geometry). Each path is a segmenter
(:mod:`edge.picking.segmenter`) handed to :func:`edge.picking.pick_one`; the
reference is the K-means segmenter with scikit-learn's clustering and skimage's
thinning plugged in. The last line on stdout is one JSON object.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS"):
    os.environ[_var] = "1"

import argparse  # noqa: E402
import json  # noqa: E402
import logging  # noqa: E402
import platform  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

logger = logging.getLogger(__name__)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--rois", type=int, default=40, help="ROIs to time (default 40)")
    parser.add_argument("--seed", type=int, default=2000, help="seed of the first scene (default 2000)")
    parser.add_argument("--repeat", type=int, default=3, help="timings per ROI and path; the best is kept")
    parser.add_argument("--config", default=None, help="YAML config whose picking section is used")
    parser.add_argument("--lean-only", action="store_true", help="skip the (slow) reference path")
    parser.add_argument("--json", action="store_true", help="print only the JSON summary on stdout")


def reference_segment(roi_bgr, *, space, k_min, k_max, n_init, sample_px, max_iter, seed):
    """The paper's segmentation with scikit-learn on every pixel (reference path).

    ``sample_px`` and ``max_iter`` are ignored: every pixel is used, and scikit-learn
    runs to its own convergence.
    """
    from sklearn.cluster import KMeans
    from sklearn.metrics import silhouette_score

    from edge.picking.kmeans import Clustering
    from edge.picking.segment import Segmentation, roi_features

    h, w = roi_bgr.shape[:2]
    x = roi_features(roi_bgr, space=space)
    ks = [k for k in range(k_min, k_max + 1) if k < x.shape[0]]
    fits, scores = [], []
    for k in ks:
        km = KMeans(n_clusters=k, init="k-means++", n_init=n_init, random_state=seed).fit(x)
        fits.append(km)
        n_lab = len(np.unique(km.labels_))
        scores.append(silhouette_score(x, km.labels_) if 2 <= n_lab < x.shape[0] else np.nan)
    sil = np.full(k_max - k_min + 1, np.nan)
    sil[: len(scores)] = scores
    if not scores or np.all(np.isnan(scores)):
        cl = Clustering(1, x[:1].copy(), 0.0, sil, k_min, np.zeros(h * w, np.int32), 0, ())
        return Segmentation((h, w), x, cl, np.zeros((h, w), np.int32))
    i = int(np.nanargmax(scores))
    best = fits[i]
    cl = Clustering(ks[i], best.cluster_centers_.astype(np.float32), float(best.inertia_), sil, k_min,
                    best.labels_.astype(np.int32), int(best.n_iter_),
                    tuple(f.cluster_centers_.astype(np.float32) for f in fits))
    return Segmentation((h, w), x, cl, best.labels_.reshape(h, w).astype(np.int32))


def reference_thin(mask):
    from skimage.morphology import skeletonize

    return skeletonize(np.asarray(mask, bool), method="zhang")


def _rois(count: int, seed: int):
    """(frame, box) pairs of labelled synthetic stems, from ``seed`` upwards."""
    from edge.sim.scene import SceneOptions
    from tomato_edge_tools.eval_picking import iter_stems

    out = []
    for scene, stems in iter_stems(count, seed, SceneOptions()):
        out.extend((scene.frame, s.box_xyxy_px) for s in stems)
    return out[:count]


def _time(fn, repeat: int) -> tuple[float, float, object]:
    """Best wall-clock and best thread-CPU time of ``repeat`` calls, in ms, and the last result.

    On a shared machine the wall clock also counts the time the thread waited for a
    core; the thread's CPU time does not, so both are reported.
    """
    best = best_cpu = float("inf")
    res = None
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.thread_time()
        res = fn()
        c1, t1 = time.thread_time(), time.perf_counter()
        best, best_cpu = min(best, t1 - t0), min(best_cpu, c1 - c0)
    return best * 1e3, best_cpu * 1e3, res


def _iou(a: np.ndarray | None, b: np.ndarray | None) -> float | None:
    if a is None or b is None:
        return None
    union = np.logical_or(a, b).sum()
    return float(np.logical_and(a, b).sum() / union) if union else 1.0


def bench(rois, config, *, repeat: int = 3, reference: bool = True, progress: bool = True) -> dict:
    from tqdm import tqdm

    from edge.picking import geometry
    from edge.picking.pipeline import pick_one
    from edge.picking.segmenter import kmeans_segmenter_for, segmenter_for

    picking, geo = config.picking, config.geometry
    T = geometry.check_rigid(geo.T_base_cam)
    # The reference is the paper's K-means path; with the stem map on (the default) the
    # lean K-means path is timed as well, so that its speed-up and its agreement with
    # the reference are still measured.
    timed = {"lean": segmenter_for(picking)}
    if picking.stem_map is not None:
        timed["kmeans"] = kmeans_segmenter_for(picking)
    lean_kmeans = timed.get("kmeans", timed["lean"])
    ref_segmenter = kmeans_segmenter_for(picking, segment_fn=reference_segment, thin_fn=reference_thin)
    ms: dict[str, list[float]] = {name: [] for name in timed}
    cpu: dict[str, list[float]] = {name: [] for name in timed}
    ref_ms, ref_cpu, same_k, ious = [], [], [], []
    steps: dict[str, list[float]] = {}
    for frame, box in tqdm(rois, file=sys.stderr, disable=not progress, desc="bench picking", unit="roi"):
        for name, seg in timed.items():
            t, c, res = _time(lambda f=frame, b=box, sg=seg: pick_one(f, b, 1.0, picking, geo, T, segmenter=sg),
                              repeat)
            ms[name].append(t)
            cpu[name].append(c)
            if name == "lean":
                for step, v in res.debug.get("t_steps_ms", {}).items():
                    steps.setdefault(step, []).append(v)
        if not reference:
            continue
        t, c, _ = _time(lambda f=frame, b=box: pick_one(f, b, 1.0, picking, geo, T, segmenter=ref_segmenter), 1)
        ref_ms.append(t)
        ref_cpu.append(c)
        # Untimed runs keeping the masks, to compare what the two K-means paths found.
        lean = pick_one(frame, box, 1.0, picking, geo, T, segmenter=lean_kmeans, keep_images=True)
        ref = pick_one(frame, box, 1.0, picking, geo, T, segmenter=ref_segmenter, keep_images=True)
        same_k.append(lean.debug.get("k") == ref.debug.get("k"))
        iou = _iou(lean.debug.get("stem_mask"), ref.debug.get("stem_mask"))
        if iou is not None:
            ious.append(iou)

    def pct(v, q):
        return round(float(np.percentile(v, q)), 3) if len(v) else None

    def ratio(a, b):
        return round(a / b, 1) if a is not None and b else None

    out = {
        "n_rois": len(rois),
        "repeat": repeat,
        "segmenter": "stem_map" if "kmeans" in timed else "kmeans",
        "lean_ms_p50": pct(ms["lean"], 50),
        "lean_ms_p95": pct(ms["lean"], 95),
        "reference_ms_p50": pct(ref_ms, 50),
        "reference_ms_p95": pct(ref_ms, 95),
        "speedup_p50": ratio(pct(ref_ms, 50), pct(ms["lean"], 50)),
        "lean_cpu_ms_p50": pct(cpu["lean"], 50),
        "lean_cpu_ms_p95": pct(cpu["lean"], 95),
        # Per step, from the last lean run of each ROI that reached a depth ("mask" is
        # the ROI and the stem's mask, by whichever segmenter the config chooses).
        "lean_steps_ms_p50": {name: pct(v, 50) for name, v in steps.items()},
        "reference_cpu_ms_p50": pct(ref_cpu, 50),
        "same_k_as_reference": round(float(np.mean(same_k)), 4) if same_k else None,
        "stem_iou_vs_reference_median": round(float(np.median(ious)), 4) if ious else None,
        "stem_iou_vs_reference_ge_0_95": round(float(np.mean(np.asarray(ious) >= 0.95)), 4) if ious else None,
        "threads": os.environ.get("OMP_NUM_THREADS"),
        "cpu": platform.processor() or platform.machine(),
        "load_avg_1m": round(os.getloadavg()[0], 2) if hasattr(os, "getloadavg") else None,
        "cpu_count": os.cpu_count(),
    }
    if "kmeans" in timed:
        out.update(kmeans_ms_p50=pct(ms["kmeans"], 50), kmeans_ms_p95=pct(ms["kmeans"], 95),
                   speedup_kmeans_p50=ratio(pct(ref_ms, 50), pct(ms["kmeans"], 50)),
                   lean_over_kmeans_p50=round(float(np.median(np.asarray(ms["lean"]) / np.asarray(ms["kmeans"]))), 3))
    return out


def main(args) -> int:
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:   # scikit-learn brings it; without it the env variables above hold
        threadpool_limits = None
    from tomato_edge_tools.eval_picking import build_config

    if args.rois < 1 or args.repeat < 1:
        print("tomato-edge bench picking: --rois and --repeat must be >= 1", file=sys.stderr)
        return 64
    config = build_config(argparse.Namespace(config=args.config, feature_space=None,
                                             no_surface_to_axis=False, set=[]))
    rois = _rois(args.rois, args.seed)
    if threadpool_limits is not None:
        with threadpool_limits(limits=1):
            out = bench(rois, config, repeat=args.repeat, reference=not args.lean_only)
    else:
        out = bench(rois, config, repeat=args.repeat, reference=not args.lean_only)
    if not args.json:
        for k in ("lean_ms_p50", "lean_ms_p95", "kmeans_ms_p50", "reference_ms_p50", "reference_ms_p95",
                  "speedup_p50", "speedup_kmeans_p50"):
            if k in out:
                print(f"{k}: {out[k]}")
    print(json.dumps(out, sort_keys=True))
    return 0
