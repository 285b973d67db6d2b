"""The picking path (paper sections 2.3.4 to 2.3.7): boxes in, 3-D picking points out.

``pick(frame, detections, picking, geometry)`` is the entry point, with the
``picking`` and ``geometry`` settings; the steps live in their own modules (roi,
segmenter, morphology, point, depth, geometry) so each can be tested and timed
alone. The stem's mask comes from the segmenter the settings choose
(:func:`edge.picking.segmenter.segmenter_for`): by default the learned stem map,
else the paper's K-means (segment, kmeans) and a choice of the stem's piece (stem,
ranker). ``warm_up(space, stem_ranker=..., stem_map=...)`` does the first ROI's
one-off work (OpenCV's colour tables, loading the learned models) at start-up.
"""

from edge.picking.pipeline import pick, pick_one, warm_up

__all__ = ["pick", "pick_one", "warm_up"]
