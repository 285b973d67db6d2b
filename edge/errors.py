"""One base error, one subclass per boundary.

The service loop catches these at the top and decides what to do: reconnect the
camera, put the link in a safe state, or exit. Anything else is a bug.
"""


class TomatoEdgeError(Exception):
    """Base of every error this package raises on purpose."""


class ConfigError(TomatoEdgeError):
    """The configuration is missing, unreadable or invalid."""


class CameraError(TomatoEdgeError):
    """The camera (live, recording or synthetic) failed or vanished."""


class ModelError(TomatoEdgeError):
    """A model artefact or its card is missing, corrupt or inconsistent."""


class LinkError(TomatoEdgeError):
    """The link to the arm controller failed."""


class PickingError(TomatoEdgeError):
    """The picking path was called with inputs it cannot work on."""
