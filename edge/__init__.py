"""tomato-edge runtime: camera -> stem detector -> picking point -> arm link.

Nothing in this package imports torch or ultralytics; models reach it as ONNX or
OpenVINO IR with a model card.
"""

__version__ = "0.1.0"
