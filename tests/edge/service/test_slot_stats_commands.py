"""The loop's small parts: the latest-frame slot, rolling statistics, controller commands."""

from __future__ import annotations

import math
import threading
import time

from edge.service.commands import CommandState
from edge.service.slot import LatestSlot
from edge.service.stats import RollingStats
from firmware_link.messages import CommandCode


def test_slot_keeps_the_latest_and_counts_what_it_overwrote():
    slot: LatestSlot[int] = LatestSlot()
    for i in range(5):
        slot.put(i)
    assert slot.take(0.0) == 4
    assert slot.dropped == 4 and slot.put_count == 5
    assert slot.take(0.01) is None


def test_slot_take_wakes_on_put_and_on_close():
    slot: LatestSlot[int] = LatestSlot()
    threading.Timer(0.05, slot.put, args=(7,)).start()
    assert slot.take(2.0) == 7
    t = threading.Timer(0.05, slot.close)
    t.start()
    assert slot.take(2.0) is None
    t.join()


def test_slot_discard_forgets_an_untaken_frame():
    slot: LatestSlot[int] = LatestSlot()
    slot.put(1)
    slot.discard()
    assert slot.take(0.0) is None and slot.dropped == 0


def test_rolling_stats_window_and_percentiles():
    st = RollingStats(window=10)
    assert math.isnan(st.percentile("detect", 50)) and st.fps() == 0.0
    for i in range(20):
        st.add({"capture": 1.0, "detect": float(i), "pick": 2.0, "publish": 0.1}, 10.0 + i, t_done_s=i * 0.1)
    assert st.frames == 20
    # Only the last 10 (10..19) count.
    assert st.percentile("detect", 50) == 14.5
    assert abs(st.fps() - 10.0) < 1e-9
    s = st.summary()
    assert set(s["stage_ms_p50"]) == {"capture", "detect", "pick", "publish"}
    assert s["latency_ms_p50"] == 24.5


def test_commands_pause_resume_and_one_request():
    c = CommandState()
    c.apply(CommandCode.PAUSE)
    assert c.paused
    c.apply(CommandCode.REQUEST_TARGETS)
    assert c.take_one_shot() is True and c.take_one_shot() is False
    c.apply(CommandCode.RESUME)
    assert not c.paused
    c.apply(99)
    assert c.received == {"pause": 1, "request_targets": 1, "resume": 1, "unknown": 1}


def test_a_lossless_slot_makes_the_writer_wait_for_the_reader():
    slot: LatestSlot[int] = LatestSlot(lossless=True)
    got: list[int] = []

    def reader():
        while (item := slot.take(1.0)) is not None:
            got.append(item)
            if item == 49:
                return

    t = threading.Thread(target=reader)
    t.start()
    for i in range(50):
        slot.put(i)
    t.join(5)
    assert got == list(range(50)) and slot.dropped == 0


def test_closing_a_lossless_slot_releases_a_waiting_writer():
    slot: LatestSlot[int] = LatestSlot(lossless=True)
    slot.put(1)
    t = threading.Thread(target=slot.put, args=(2,))
    t.start()
    time.sleep(0.05)
    assert t.is_alive()
    slot.close()
    t.join(2)
    assert not t.is_alive()


def test_a_frame_stamped_ahead_of_the_clock_reports_no_negative_latency_to_the_controller():
    """A recording played without real time keeps its recorded intervals, so a frame's capture time
    can run ahead of the host's clock; the status the wire carries must still encode."""
    from firmware_link.messages import State
    from firmware_link.targets import status_values

    st = RollingStats(window=10)
    st.add({}, 12.0)
    st.add({}, -94.6)
    assert st.latest_latency_ms() == 0.0
    status_values(State.PAUSED, 0, 18.2, st.latest_latency_ms())   # raised TargetValueError before
