"""The picking path (paper sections 2.3.4 to 2.3.7): boxes in, 3-D picking points out.

``pick(frame, detections, config)`` is the entry point; the steps live in their own
modules (roi, segment/kmeans, stem, morphology, point, depth, geometry) so each can
be tested and timed alone; by default the stem's mask comes from the learned stem
map (stem_map) rather than from K-means (segment/kmeans, stem, ranker).
``warm_up(space, stem_ranker=..., stem_map=...)`` does the first ROI's one-off work
(OpenCV's colour tables, loading the learned models) at start-up.
"""

from edge.picking.pipeline import pick, pick_one, warm_up

__all__ = ["pick", "pick_one", "warm_up"]
