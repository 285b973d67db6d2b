"""The ``tracking:`` section of the config: how picking targets are followed over frames.

Validators check values only. The defaults suit a camera on an arm that approaches
the crop slowly and reports its pose with every frame; :mod:`edge.track.tracker`
says how far the gates tolerate motion that is not reported.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field


class TrackingConfig(BaseModel):
    """Association gates, fusion and limits of :class:`edge.track.Tracker`."""

    model_config = ConfigDict(extra="forbid")

    mode: Literal["fused", "off"] = Field(
        "fused", description="fused: each target's point is fused over the frames of its track and published once "
                             "confirmed; off: the paper's single-frame behaviour, each frame's own measured point "
                             "(tracks still give stable ids).")
    motion: Literal["auto", "static", "constant_velocity"] = Field(
        "auto", description="How a track's points are fused. static: a robust mean, for stems that stand still in "
                            "the base frame; constant_velocity: a robust straight line over time read at the current "
                            "frame, for stems that drift because the camera moves unreported (noisier, but it does "
                            "not lag); auto: static for frames that come with the camera's pose (T_base_cam), "
                            "constant_velocity for frames without.")
    gate_mm: float = Field(
        25.0, gt=0.0, le=500.0, description="Largest base-frame distance (mm) between a track's point and a new "
                                            "measurement that may be associated. Unreported camera motion between "
                                            "two sightings must stay below it.")
    iou_min: float = Field(
        0.2, ge=0.0, lt=1.0, description="Smallest box IoU with a track's last box for an association made on the "
                                         "image alone (a measurement or track without a 3-D point).")
    iou_weight: float = Field(
        0.5, ge=0.0, le=10.0, description="Weight of (1 - IoU) beside distance / gate_mm in the association cost "
                                          "of two 3-D points: box overlap as a second cue.")
    reseed_after: int = Field(
        2, ge=1, le=64, description="Consecutive frames whose direct (D) point lies beyond gate_mm of a track "
                                    "(associated by its box) after which the track restarts its fusion from the new points: the stem, or "
                                    "the camera unreported, has moved. Fewer are taken as depth outliers and left out.")
    max_age_s: float = Field(
        0.5, gt=0.0, le=60.0, description="A track unseen for longer than this (capture time) is dropped.")
    min_confirmations: int = Field(
        3, ge=1, le=64, description="Frames with a measured depth a track needs before its fused point is published.")
    window: int = Field(
        8, ge=1, le=64, description="Most recent measured points a track keeps and fuses.")
    d1_weight: float = Field(
        0.2, gt=0.0, le=1.0, description="Weight of a point whose depth came from secondary extraction (D1) against "
                                         "1 for a direct depth (D): D1 reads the stem's surface mask, which is biased "
                                         "on thin stems, so it counts less wherever D is also at hand.")
    outlier_mm: float = Field(
        6.0, gt=0.0, le=200.0, description="Points further than this (mm) from the track's weighted median are left "
                                           "out of the fused mean.")
    max_tracks: int = Field(
        64, ge=1, le=4096, description="Size of the track table; a measurement that would open a track beyond it "
                                       "is dropped and counted.")
