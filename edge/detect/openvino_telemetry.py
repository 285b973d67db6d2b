"""Keep OpenVINO's usage telemetry off: the appliance sends nothing anywhere.

``import openvino`` loads its model converter, which reports a usage event to
Google Analytics from a worker thread, and writes a client id and counters under
``~/intel``, unless a consent file (``~/intel/openvino_telemetry`` holding 0, what
``opt_in_out --opt_out`` writes) says no. NNCF reports through the same library.
There is no switch but that file, and a robot must neither try the network nor
need a writable home, so before the first ``import openvino`` this process's
consent check is made to answer "declined" and the sender is made a no-op.
"""

from __future__ import annotations


def disable_openvino_telemetry() -> bool:
    """Make OpenVINO's (and NNCF's) telemetry decline and send nothing, in this process.

    Call it before ``import openvino``. Returns False when the telemetry library is
    not installed (then there is nothing to turn off).
    """
    try:
        from openvino_telemetry.utils import opt_in_checker, sender
    except ImportError:
        return False
    declined = opt_in_checker.ConsentCheckResult.DECLINED
    opt_in_checker.OptInChecker.check = lambda self, *args, **kwargs: declined
    sender.TelemetrySender.send = lambda self, backend, message: None
    return True
