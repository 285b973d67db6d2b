"""Shared setup for the model tests."""

import os

# Before anything imports ultralytics: it decides once, at import, whether it is online,
# and these tests must never reach the network.
os.environ.setdefault("YOLO_OFFLINE", "1")
