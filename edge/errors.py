"""One base error, one subclass per boundary, and the exit status of each.

The service loop catches these at the top and decides what to do: reconnect the
camera, put the link in a safe state, or exit. Anything else is a bug.

:data:`EXIT_STATUS` is the one table from error family to process exit status
(sysexits.h codes, so systemd's ``RestartPreventExitStatus=`` and a shell script
can tell a config to fix from a camera to plug in). Every command, ``run``
included, exits through :func:`exit_status_of`. The table is ordered: the first
family an error belongs to wins, so :class:`ModelConfigError`, a model error and a
config error at once, exits as a config error.
"""

from __future__ import annotations

import reprlib

from firmware_link.errors import LinkError

# sysexits.h, plus the shell's 128 + SIGINT and 128 + SIGPIPE.
EX_OK = 0
EX_USAGE = 64
EX_DATAERR = 65
EX_UNAVAILABLE = 69
EX_SOFTWARE = 70
EX_IOERR = 74
EX_CONFIG = 78
EX_INTERRUPTED = 130
EX_PIPE = 141


class TomatoEdgeError(Exception):
    """Base of every error this package raises on purpose."""


class UsageError(TomatoEdgeError):
    """The command line asks for something the command cannot do."""


class DependencyError(TomatoEdgeError):
    """A package the command or the configured backend needs is not installed."""


class ConfigError(TomatoEdgeError):
    """The configuration is missing, unreadable or invalid."""


class CameraError(TomatoEdgeError):
    """The camera (live, recording or synthetic) failed or vanished."""


class ModelError(TomatoEdgeError):
    """A model artefact or its card is missing, corrupt or inconsistent."""


class ModelConfigError(ModelError, ConfigError):
    """The model the configuration names cannot be used as named.

    A missing ``detector.model_path``, a card that is missing, invalid or edited, an
    artefact whose hash disagrees with its card, a card that contradicts the config:
    the fix is in the config or the files it names, so it exits as a config error,
    while code that handles model errors (the demo's fallback) still catches it.
    """


class ModelRuntimeMissingError(ModelError, DependencyError):
    """The configured detector backend's runtime is not installed.

    A model error too, so that the demo falls back to ground-truth boxes.
    """


class PickingError(TomatoEdgeError):
    """The picking path was called with inputs it cannot work on."""


#: (error family, exit status), first match wins. ``firmware_link`` is not a
#: TomatoEdgeError (it imports nothing from edge), so its base error has a row.
EXIT_STATUS: tuple[tuple[type[BaseException], int], ...] = (
    (UsageError, EX_USAGE),             # a bad argument on the command line
    (DependencyError, EX_UNAVAILABLE),  # a package that is needed is not installed
    (ConfigError, EX_CONFIG),           # the config, or a file it names, is wrong
    (CameraError, EX_UNAVAILABLE),      # the camera is not there or went away
    (ModelError, EX_DATAERR),           # a model that passed its card fails at run time
    (LinkError, EX_IOERR),              # the arm controller's serial or Modbus link
    (TomatoEdgeError, EX_SOFTWARE),     # any other refusal of this package
    (KeyboardInterrupt, EX_INTERRUPTED),
)


def exit_status_of(error: BaseException) -> int | None:
    """The exit status of ``error``'s family in :data:`EXIT_STATUS`.

    Parameters
    ----------
    error : BaseException

    Returns
    -------
    int or None
        None for an error of no family in the table: a bug, which should end
        with its traceback rather than a status that blames the input.

    Examples
    --------
    >>> exit_status_of(ModelConfigError("model file not found"))
    78
    >>> exit_status_of(ValueError()) is None
    True
    """
    for family, status in EXIT_STATUS:
        if isinstance(error, family):
            return status
    return None


_REPR = reprlib.Repr()
_REPR.maxlevel, _REPR.maxlist, _REPR.maxtuple, _REPR.maxdict = 3, 6, 6, 6
_REPR.maxstring = _REPR.maxother = _REPR.maxlong = 60


def short_repr(value: object, limit: int = 120) -> str:
    """``repr(value)`` cut to at most ``limit`` characters, for quoting input in a message.

    A value in an error message comes from outside (a config, a card): bounding the
    quote keeps a huge or deeply nested value from flooding the log. Nested
    containers are cut by depth and length before any text is built, so a value
    that is large only by shared references (a YAML alias) costs no more than a
    small one.

    Examples
    --------
    >>> short_repr(list(range(100)))
    '[0, 1, 2, 3, 4, 5, ...]'
    >>> len(short_repr("x" * 1000)) <= 120
    True
    """
    text = _REPR.repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def validation_summary(error) -> str:
    """A pydantic ``ValidationError`` as one line: the first problem, and how many more.

    For messages about a file of the wrong kind (a detector card given as a stem
    map's), whose full pydantic report runs to dozens of lines.

    Examples
    --------
    >>> from pydantic import BaseModel, ValidationError
    >>> class Card(BaseModel):
    ...     name: str
    ...     size: int
    >>> try:
    ...     Card.model_validate({"size": "big"})
    ... except ValidationError as e:
    ...     print(validation_summary(e))
    name: Field required (given {'size': 'big'}) (and 1 more problem)
    """
    problems = error.errors()
    first = problems[0]
    where = ".".join(map(str, first["loc"])) or "(top level)"
    text = f"{short_repr(where, 80).strip(chr(39))}: {first['msg']} (given {short_repr(first.get('input'))})"
    if len(problems) > 1:
        text += f" (and {len(problems) - 1} more problem{'s' if len(problems) > 2 else ''})"
    return text
