"""The ``deploy:`` section of the config: the model store and the automatic rollback.

Validators check values only; they never touch the disk, so a config can be
checked on a machine where the state directory does not exist yet.
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field


class DeployConfig(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    state_dir: str = Field("/var/lib/tomato-edge", description="State directory that holds the model store (models/<id>/) and active.json; the systemd unit's StateDirectory=. `model install --state-dir` overrides it.")
    max_models: int = Field(5, ge=1, le=1000, description="Models kept in the store; beyond it the oldest go, but never the active one, the previous one or the newest.")
    latency_budget_ms: float = Field(1000.0, gt=0, le=60000, description="Median detector time on install's check scene, on this machine, that a model must meet to be installed.")
    check_runs: int = Field(5, ge=1, le=50, description="Timed detector runs on install's check scene; their median is held against latency_budget_ms.")
    check_seed: int = Field(20240, description="Seed of install's fixed check scene (edge.sim.scene.render_scene).")
    min_free_mb: float = Field(64.0, ge=0, le=1_000_000, description="Free space the state directory's file system must keep after a model is copied in; less and the install is refused before it writes.")
    rollback_window_s: float = Field(300.0, ge=0, le=86400, description="After a switch, a detector fault within this many seconds returns the service to the previous model by itself, which stays loaded until then.")
    rollback_fault_s: float = Field(0.0, ge=0, le=3600, description="How long the detector fault must last within the window before the rollback; 0 rolls back at the first fault.")
    ran_ok_frames: int = Field(100, ge=1, le=1_000_000, description="Frames the service must run on a model, with no detector fault, before the store records that it ran.")
