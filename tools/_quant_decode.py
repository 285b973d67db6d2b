"""Find the YOLOv8 head's decode subgraph, which INT8 quantisation must leave in float.

The exported head ends in arithmetic, not learned layers: the three levels' box
and class maps are reshaped and concatenated, the box distributions go through
the DFL (softmax, then a fixed 1x1 convolution that takes their expectation), the
distances become pixel boxes (anchor points plus and minus, times the stride) and
the class logits go through a sigmoid. One output tensor then holds boxes in
0..imgsz pixels next to scores in 0..1; one int8 scale across both keeps neither
(mAP drops to 0), and the DFL's softmax needs float resolution too.

Rather than matching node names, the subgraph is found from the graph itself:
walk back from the model output and stop at the learned convolutions that feed
the head (the last convolution of each cv2/cv3 branch). Everything the walk
passes is decode. The DFL convolution is recognised as the one fed by a softmax,
and kept. The same walk serves ONNX graphs (ONNX Runtime) and OpenVINO models
(NNCF), through :func:`walk_back`.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from edge.errors import ModelError

logger = logging.getLogger(__name__)

# Op types of learned layers, lower case (ONNX "Conv", OpenVINO "Convolution", ...).
_LAYER_TYPES = frozenset({"conv", "convolution", "groupconvolution", "gemm", "matmul", "convtranspose"})
_SOFTMAX_TYPES = frozenset({"softmax"})
_SIGMOID_TYPES = frozenset({"sigmoid"})


@dataclass(frozen=True)
class DecodeScope:
    """The nodes to keep in float, and what the walk stopped at.

    Attributes
    ----------
    names : list of str
        Decode node names, in walk order.
    types : dict
        Name -> op type, for logs and checks.
    boundary : list of str
        The learned layers the walk stopped at (the head's last convolutions).
    """

    names: list[str]
    types: dict[str, str]
    boundary: list[str]


def walk_back(outputs: Iterable, inputs_of: Callable[[object], list],
              type_of: Callable[[object], str], name_of: Callable[[object], str],
              is_constant: Callable[[object], bool]) -> DecodeScope:
    """Collect the nodes between the model output and the head's last learned layers.

    Parameters
    ----------
    outputs : iterable
        The nodes that produce the model outputs.
    inputs_of : callable
        Node -> the nodes that produce its inputs (graph inputs and weights omitted).
    type_of, name_of : callable
        Node -> op type, node -> unique name.
    is_constant : callable
        Node -> whether it only produces a constant (not part of any data path).

    Returns
    -------
    DecodeScope

    Raises
    ------
    ModelError
        No softmax (DFL) or sigmoid (class scores) on the way, or fewer than two
        learned layers where the walk stopped: not an exported YOLOv8 detection head.
    """
    seen: set = set()
    names: list[str] = []
    types: dict[str, str] = {}
    boundary: list[str] = []
    stack = list(outputs)
    while stack:
        node = stack.pop()
        key = name_of(node)  # runtime wrappers need not hash alike; names are unique
        if key in seen:
            continue
        seen.add(key)
        if is_constant(node):
            continue
        kind = type_of(node).lower()
        producers = inputs_of(node)
        if kind in _LAYER_TYPES and not any(type_of(p).lower() in _SOFTMAX_TYPES for p in producers):
            boundary.append(name_of(node))
            continue
        if kind == "add" and _is_bias_add(producers, type_of, is_constant, inputs_of):
            # OpenVINO splits a biased convolution into Convolution + Add(constant):
            # the pair is one learned layer.
            boundary.append(name_of(node))
            continue
        names.append(name_of(node))
        types[name_of(node)] = type_of(node)
        stack.extend(producers)
    found = {t.lower() for t in types.values()}
    if not found & _SOFTMAX_TYPES or not found & _SIGMOID_TYPES or len(boundary) < 2:
        raise ModelError(
            f"cannot find the YOLOv8 head's decode in the graph (walked {len(names)} nodes from the "
            f"output: softmax {'found' if found & _SOFTMAX_TYPES else 'missing'}, sigmoid "
            f"{'found' if found & _SIGMOID_TYPES else 'missing'}, {len(boundary)} head convolutions): "
            f"not an ultralytics YOLOv8 detection export?")
    return DecodeScope(names=names, types=types, boundary=boundary)


def _is_bias_add(producers: list, type_of, is_constant, inputs_of) -> bool:
    if len(producers) != 2:
        return False
    convs = [p for p in producers if type_of(p).lower() in _LAYER_TYPES]
    consts = [p for p in producers if is_constant(p)]
    if len(convs) != 1 or len(consts) != 1:
        return False
    return not any(type_of(q).lower() in _SOFTMAX_TYPES for q in inputs_of(convs[0]))


def onnx_decode_scope(model) -> DecodeScope:
    """The decode subgraph of an ONNX ``ModelProto``; names are ``NodeProto.name``.

    Raises
    ------
    ModelError
        See :func:`walk_back`; also a decode node without a name (ONNX Runtime
        can only exclude nodes by name).
    """
    graph = model.graph
    producer = {}
    for i, node in enumerate(graph.node):
        for out in node.output:
            producer[out] = i
    initialisers = {t.name for t in graph.initializer}

    def inputs_of(i):
        return [producer[x] for x in graph.node[i].input if x and x in producer and x not in initialisers]

    scope = walk_back(
        [producer[o.name] for o in graph.output if o.name in producer],
        inputs_of,
        lambda i: graph.node[i].op_type,
        lambda i: graph.node[i].name or f"#{i}",
        lambda i: graph.node[i].op_type == "Constant",
    )
    unnamed = [n for n in scope.names if n.startswith("#")]
    if unnamed:
        raise ModelError(f"{len(unnamed)} decode nodes of the ONNX graph have no name; name them "
                         f"(see name_unnamed_nodes) before quantising")
    return scope


def name_unnamed_nodes(model, prefix: str = "node") -> int:
    """Give every unnamed node of an ONNX graph a unique name, in place; returns how many."""
    taken = {n.name for n in model.graph.node if n.name}
    count = 0
    for i, node in enumerate(model.graph.node):
        if not node.name:
            name = f"{prefix}_{node.op_type}_{i}"
            while name in taken:
                name += "_"
            node.name = name
            taken.add(name)
            count += 1
    return count


def openvino_decode_scope(model) -> DecodeScope:
    """The decode subgraph of an ``openvino.Model``; names are friendly names (NNCF's)."""

    def inputs_of(op):
        return [i.get_source_output().get_node() for i in op.inputs()]

    results = [r.input(0).get_source_output().get_node() for r in model.get_results()]
    return walk_back(results, inputs_of, lambda op: op.get_type_name(),
                     lambda op: op.get_friendly_name(),
                     lambda op: op.get_type_name() == "Constant")
