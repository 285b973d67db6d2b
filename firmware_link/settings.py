"""Configuration of the link to the arm controller (the ``link:`` section).

Validators check values only; they never open a port or touch the disk, so a
config can be checked on a machine without the hardware.
"""

from __future__ import annotations

import logging
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

logger = logging.getLogger(__name__)

__all__ = ["LinkConfig"]


class LinkConfig(BaseModel):
    """How the appliance talks to the arm controller.

    ``protocol`` picks the backend: ``framed`` (COBS frames to a microcontroller),
    ``modbus`` (Modbus RTU server for a PLC) or ``none`` (no link is opened;
    published targets are checked and dropped).
    """

    model_config = ConfigDict(extra="forbid")

    protocol: Literal["framed", "modbus", "none"] = Field(
        default="none",
        description="Link backend: 'framed' (MCU), 'modbus' (PLC, Modbus RTU server) or "
        "'none' (no port is opened).",
    )
    port: str = Field(
        default="/dev/ttyUSB0",
        min_length=1,
        description="Serial device path (a udev symlink such as /dev/tomato-arm is best).",
    )
    baud: int = Field(
        default=115200, ge=1200, le=4_000_000, description="Baud rate, bits per second."
    )
    parity: Literal["N", "E", "O"] = Field(
        default="N", description="Parity: N(one), E(ven) or O(dd). Modbus RTU often uses E."
    )
    stopbits: Literal[1, 2] = Field(default=1, description="Stop bits, 1 or 2.")
    device_id: int = Field(
        default=1,
        ge=0,
        le=0xFFFF,
        description="This appliance's id, sent in HELLO on the framed link (u16).",
    )
    unit_id: int = Field(
        default=1,
        ge=1,
        le=247,
        description="Modbus unit (slave) id this appliance answers to; requests for "
        "any other id, broadcasts included, get no reply at all.",
    )
    targets_policy: Literal["fire_and_forget", "acked"] = Field(
        default="acked",
        description="Framed link: send TARGETS once ('fire_and_forget') or wait for an "
        "ACK and resend on timeout ('acked').",
    )
    retry_count: int = Field(
        default=2,
        ge=0,
        le=20,
        description="Framed link, acked policy: resends of one TARGETS frame before it "
        "is given up.",
    )
    retry_timeout_s: float = Field(
        default=0.05,
        gt=0,
        le=10,
        description="Framed link, acked policy: seconds to wait for an ACK before resending.",
    )
    heartbeat_period_s: float = Field(
        default=0.2,
        gt=0,
        le=60,
        description="Seconds between heartbeats (framed STATUS; Modbus heartbeat register).",
    )
    link_down_timeout_s: float = Field(
        default=1.0,
        gt=0,
        le=600,
        description="Seconds without any valid frame (framed) or request (Modbus) from "
        "the controller before the link is declared down.",
    )
    reconnect_backoff_min_s: float = Field(
        default=0.1, gt=0, le=60, description="First wait before reopening a lost port, seconds."
    )
    reconnect_backoff_max_s: float = Field(
        default=5.0,
        gt=0,
        le=600,
        description="Longest wait between reopen attempts; the wait doubles up to this.",
    )
    queue_depth: int = Field(
        default=2,
        ge=1,
        le=64,
        description="Unsent TARGETS kept; when full the oldest is dropped (newest wins).",
    )
    command_queue_depth: int = Field(
        default=16,
        ge=1,
        le=1024,
        description="Controller commands kept for Link.get_command(); when full, further "
        "commands are refused (framed NACK busy, Modbus exception 06), never confirmed "
        "and dropped.",
    )
    targets_max_age_s: float = Field(
        default=0.5,
        gt=0,
        le=60,
        description="TARGETS older than this (since publish) are never sent, and the "
        "Modbus target block is cleared; a stale point is worse than none.",
    )
    write_timeout_s: float = Field(
        default=0.5,
        gt=0,
        le=60,
        description="Seconds a serial write may block before the port is treated as lost.",
    )
    ring_size: int = Field(
        default=32,
        ge=1,
        le=4096,
        description="Frames kept in the ring dumped into the log on a link error.",
    )

    @model_validator(mode="after")
    def _check_relations(self) -> LinkConfig:
        if self.reconnect_backoff_max_s < self.reconnect_backoff_min_s:
            raise ValueError(
                f"reconnect_backoff_max_s={self.reconnect_backoff_max_s} is below "
                f"reconnect_backoff_min_s={self.reconnect_backoff_min_s}"
            )
        # One lost heartbeat must not declare the link down.
        if self.link_down_timeout_s < 2 * self.heartbeat_period_s:
            raise ValueError(
                f"link_down_timeout_s={self.link_down_timeout_s} must be at least twice "
                f"heartbeat_period_s={self.heartbeat_period_s}"
            )
        if self.targets_max_age_s <= self.retry_timeout_s and self.targets_policy == "acked":
            raise ValueError(
                f"targets_max_age_s={self.targets_max_age_s} leaves no time for one retry "
                f"(retry_timeout_s={self.retry_timeout_s})"
            )
        return self
