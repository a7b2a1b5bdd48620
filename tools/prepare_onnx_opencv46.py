#!/usr/bin/python3
"""Rewrites an ONNX model so OpenCV DNN 4.6 (Debian 12) can run it: the constant operand
of every Add / Sub / Mul / Div whose shape differs from the node's output is replaced by a
copy broadcast to the full output shape. OpenCV 4.6 has no broadcasting element-wise
layer (it arrived in 4.7), so e.g. a LayerNorm weight [384] times tokens [1,1370,384] or
YOLOv8's anchor/stride constants fail with "start <= (int)shape.size() ..." or
"parseBias blob_0.size == blob_1.size" (docs/models.md). Needs static shapes: export with
fixed input sizes and constant-fold first (onnxsim), then run this.

Usage: prepare_onnx_opencv46.py IN.onnx OUT.onnx   (prints what it changed)
Only python3-onnx and numpy are needed (Debian packages).
"""
import sys

import numpy as np
import onnx
from onnx import numpy_helper, shape_inference

ELEMENTWISE = {"Add", "Sub", "Mul", "Div"}


def static_shapes(model):
    """Tensor name -> static shape tuple, for every tensor shape inference resolves."""
    inferred = shape_inference.infer_shapes(model)
    shapes = {}
    for vi in list(inferred.graph.value_info) + list(inferred.graph.input) + list(inferred.graph.output):
        dims = vi.type.tensor_type.shape.dim
        if dims and all(d.HasField("dim_value") for d in dims):
            shapes[vi.name] = tuple(d.dim_value for d in dims)
    return shapes


def constants(graph):
    """Name -> numpy array of initialisers and Constant-node outputs."""
    values = {t.name: numpy_helper.to_array(t) for t in graph.initializer}
    for node in graph.node:
        if node.op_type == "Constant" and node.attribute and node.attribute[0].name == "value":
            values[node.output[0]] = numpy_helper.to_array(node.attribute[0].t)
    return values


def prepare(model):
    shapes = static_shapes(model)
    values = constants(model.graph)
    changed = []
    for node in model.graph.node:
        if node.op_type not in ELEMENTWISE or len(node.input) != 2:
            continue
        out_shape = shapes.get(node.output[0])
        if out_shape is None:
            continue
        for slot, name in enumerate(node.input):
            other = node.input[1 - slot]
            if name not in values or other in values:
                continue
            value = values[name]
            if value.shape == out_shape or value.size == 1:
                continue  # same shape, or a scalar (OpenCV 4.6 handles both)
            full = np.ascontiguousarray(np.broadcast_to(value, out_shape))
            new_name = f"{name}__bcast_{node.output[0]}"
            model.graph.initializer.append(numpy_helper.from_array(full.astype(value.dtype), new_name))
            node.input[slot] = new_name
            changed.append(f"{node.op_type} {node.output[0]}: {name} {value.shape} -> {out_shape}")
    used = {i for node in model.graph.node for i in node.input}
    dead = [t for t in model.graph.initializer if t.name not in used]
    for t in dead:
        model.graph.initializer.remove(t)
    return changed


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: prepare_onnx_opencv46.py IN.onnx OUT.onnx")
    model = onnx.load(sys.argv[1])
    changed = prepare(model)
    onnx.checker.check_model(model)
    onnx.save(model, sys.argv[2])
    for line in changed:
        print(line)
    print(f"{len(changed)} constant operand(s) pre-broadcast -> {sys.argv[2]}")


if __name__ == "__main__":
    main()
