"""Settings of the stem detector."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field


class DetectorConfig(BaseModel):
    model_config = ConfigDict(extra="forbid")

    backend: Literal["onnxruntime", "openvino", "oracle"] = Field(
        "openvino", description="Inference backend. 'oracle' uses the synthetic camera's ground-truth boxes (tests and evaluation of the picking path only).")
    model_path: str | None = Field(
        None, description="Model artefact (.onnx or OpenVINO .xml); its card is the same path with .card.json. Unset: the shipped default for the backend.")
    device: str = Field("CPU", description="OpenVINO device: CPU, GPU, NPU or AUTO.")
    precision: Literal["int8", "fp32"] = Field("int8", description="Which shipped artefact to load when model_path is unset; FP32 is forced to f32 on OpenVINO.")
    inference_precision: Literal["auto", "f32", "bf16", "f16"] = Field(
        "auto", description="OpenVINO INFERENCE_PRECISION_HINT for the layers that are not INT8. 'auto' is f32, so that FP32 models really run in f32 and the box decode of INT8 models stays exact (the CPU plugin would pick bf16 on CPUs that have it).")
    imgsz: int | None = Field(
        None, ge=32, le=4096, description="Network input size the model must have, in pixels (a square input's side, a rectangular one's longest side); a model card that says otherwise is refused. Unset: the card's.")
    class_names: list[str] | None = Field(
        None, description="Class names, in id order, the model must have; a model card that says otherwise is refused. Unset: the card's.")
    colour_balance: Literal["model", "grey_world", "none"] = Field(
        "model", description="Colour balance of the frames before the network. 'model': what the model card's normalisation says (a model trained on grey-world balanced frames gets them). 'grey_world': each frame's channel means are brought to the simulator's balance, which divides a colour cast out, for a model trained on plain frames too. 'none': plain frames, x/255 (the paper's way).")
    conf_threshold: float = Field(0.25, ge=0.0, le=1.0, description="Minimum class score kept.")
    iou_threshold: float = Field(0.45, ge=0.0, le=1.0, description="IoU above which NMS suppresses a box.")
    box_merge_iou: float | None = Field(
        0.6, ge=0.0, le=1.0, description="Box voting after NMS (merge-NMS): each kept box moves to the score-weighted mean of the candidates of its class that overlap it by more than this IoU, which places it, and the picking point on its centre row, nearer the stem's middle. null: plain NMS, as ultralytics and the paper.")
    test_time_flip: bool = Field(False, description="Run the network on each frame and on its mirror image and average the two outputs anchor by anchor before NMS (edge.detect.flip). It raises mAP50 on most conditions but doubles the network's time, and the picking path's picks stay level, which is why it is off.")
    max_detections: int = Field(32, ge=1, le=300, description="Boxes kept per frame after NMS.")
    threads: int = Field(2, ge=1, le=64, description="Intra-op threads of the runtime.")
    inter_op_threads: int = Field(1, ge=1, le=64, description="ONNX Runtime inter-op threads (only used when the graph runs ops in parallel).")
    providers: list[str] = Field(
        ["CPUExecutionProvider"], description="ONNX Runtime execution providers in order of preference; any not in this build are skipped with a warning, and CPU is always the last resort.")
    cache_dir: str | None = Field(None, description="OpenVINO model cache, so the second start-up is fast; unset disables it.")
    warmup_runs: int = Field(2, ge=1, le=50, description="Inferences run at construction, before the service reports ready, so the first frame is not slow and the output layout is checked.")
