"""Commands for the people who install and service the appliance.

Each module is one ``tomato-edge`` subcommand (``add_arguments(parser)`` and
``main(args) -> int``, registered in :mod:`edge.cli`), with its work in plain
functions beside it so that tests and other tools can call them without a
command line:

* :mod:`edge.operator.calibrate_extrinsic` (``calibrate extrinsic``): the
  camera-to-base transform from point pairs (:mod:`edge.operator.extrinsic`), written
  into a config without disturbing the rest of it (:mod:`edge.operator.config_edit`);
* :mod:`edge.operator.doctor` (``doctor``): a pass/fail table of what the appliance
  needs on this machine (:mod:`edge.operator.checks`);
* :mod:`edge.operator.detect_cmd` (``detect``): the detector and the picking path on
  photos or a recording, annotated (:mod:`edge.operator.inputs`,
  :mod:`edge.operator.annotate`).
"""
