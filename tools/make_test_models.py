#!/usr/bin/python3
"""Writes tiny ONNX models with the exact input/output signatures of the real exports
tango's dnn back-ends load (docs/models.md), built only from ops OpenCV DNN 4.6 parses.
Their weights are chosen so the tests know the answer:

  fastsam.onnx          images [1,3,384,480] -> output0 [1,37,3780], output1 [1,32,96,120]
                        protos 0/1/2 = 4x4 block means of the R/G/B planes, proto 31 = 1;
                        anchors 0..3 hold the boxes/coefficients of FASTSAM_DETECTIONS.
  fastsam_names.onnx    same net, outputs named out0/out1 (wrong names)
  fastsam_shape.onnx    same boxes, but 16 prototypes (wrong shape)
  depth_anything.onnx   image [1,3,392,518] -> depth [1,392,518] = DEPTH_WEIGHTS . x + DEPTH_BIAS
  clip_image.onnx       image [B,3,224,224] -> embedding [B,8] = (mean normalised R,G,B, 0...)
  clip_text.npy         [2,8] float32: rows 'floor' (pure green), 'rug' (pure blue) as the fake
                        CLIP embeds them
  superpoint.onnx       image [1,1,H,W] -> scores [1,65,H/8,W/8] (logit k = 20 * pixel k of the
                        cell, dustbin 10), descriptors [1,256,H/8,W/8] (random 8x8 conv)
  broadcast.onnx        x [1,5,8] -> y = relu(x) * [0..7] + 1, constants of shape [8]: OpenCV 4.6
                        cannot run it until tools/prepare_onnx_opencv46.py pre-broadcasts them
  lightglue.onnx        kpts0 [1,N,2], kpts1 [1,M,2], desc0 [1,N,256], desc1 [1,M,256]
                        -> scores [1,N,M] = 10 * (desc0 . desc1^T - 1)
  global_descriptor.onnx image [1,3,240,320] -> descriptor [1,16] = global average of
                        relu(GLOBAL_WEIGHTS . normalised RGB) per channel
  global_descriptor_names.onnx  same net, output named embedding (wrong name)
  global_descriptor_shape.onnx  same net without the pooling: descriptor [1,16,240,320] (wrong shape)

Usage: make_test_models.py OUT_DIR
"""
import os
import sys

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper

OPSET = 12

# FastSAM fixture: (score, box cx, cy, w, h in letterboxed input pixels, proto coefficients).
# The 240x320 test image is letterboxed to 384x480: scale 1.5, 12 rows of padding on top.
FASTSAM_H, FASTSAM_W = 384, 480


def _fastsam_detections():
    def coeffs(**c):
        v = np.zeros(32, np.float32)
        for k, x in c.items():
            v[int(k[1:])] = x
        return v

    # Red rectangle rows 48..95, cols 64..143 of the image -> input rows 84..155, cols 96..215.
    red = (0.9, (96 + 216) / 2, (84 + 156) / 2, 120 + 16, 72 + 16, coeffs(p0=20, p31=-10))
    # Green rectangle rows 128..207, cols 160..303 -> input rows 204..323, cols 240..455.
    green = (0.8, (240 + 456) / 2, (204 + 324) / 2, 216 + 16, 120 + 16, coeffs(p1=20, p31=-10))
    # Duplicate of red at lower score: NMS (IoU 0.7) must drop it.
    dup = (0.85, red[1] + 2, red[2], red[3], red[4], coeffs(p0=20, p31=-10))
    # Whole-image box below the 0.5 confidence threshold.
    weak = (0.3, 240, 192, 480, 384, coeffs(p31=10))
    return [red, green, dup, weak]


def _const(name, array):
    return numpy_helper.from_array(np.asarray(array, np.float32), name)


def _save(graph, path):
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", OPSET)])
    model.ir_version = 7
    onnx.checker.check_model(model)
    onnx.save(model, path)


def fastsam(path, out_names=("output0", "output1"), n_protos=32):
    h, w = FASTSAM_H, FASTSAM_W
    channels = 4 + 1 + 32
    nodes, inits = [], []
    # Detection head: one zero conv per stride, flattened and concatenated like YOLOv8's.
    heads = []
    for s in (8, 16, 32):
        inits.append(_const(f"zw{s}", np.zeros((channels, 3, 1, 1))))
        nodes.append(helper.make_node("Conv", ["images", f"zw{s}"], [f"c{s}"], strides=[s, s], kernel_shape=[1, 1]))
        inits.append(numpy_helper.from_array(np.array([1, channels, -1], np.int64), f"shape{s}"))
        nodes.append(helper.make_node("Reshape", [f"c{s}", f"shape{s}"], [f"r{s}"]))
        heads.append(f"r{s}")
    nodes.append(helper.make_node("Concat", heads, ["heads"], axis=2))
    anchors = sum((h // s) * (w // s) for s in (8, 16, 32))
    table = np.zeros((1, channels, anchors), np.float32)
    for a, (score, cx, cy, bw, bh, c) in enumerate(_fastsam_detections()):
        table[0, :5, a] = (cx, cy, bw, bh, score)
        table[0, 5:, a] = c
    inits.append(_const("table", table))
    nodes.append(helper.make_node("Add", ["heads", "table"], [out_names[0]]))
    # Prototypes: 4x4 block means of R, G, B, a constant 1 in the last channel.
    pw = np.zeros((n_protos, 3, 4, 4), np.float32)
    pb = np.zeros(n_protos, np.float32)
    for k in range(3):
        pw[k, k] = 1.0 / 16
    pb[n_protos - 1] = 1.0
    inits += [_const("pw", pw), _const("pb", pb)]
    nodes.append(helper.make_node("Conv", ["images", "pw", "pb"], [out_names[1]], strides=[4, 4], kernel_shape=[4, 4]))
    graph = helper.make_graph(
        nodes, "fake_fastsam", [helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, h, w])],
        [helper.make_tensor_value_info(out_names[0], TensorProto.FLOAT, [1, channels, anchors]),
         helper.make_tensor_value_info(out_names[1], TensorProto.FLOAT, [1, n_protos, h // 4, w // 4])], inits)
    _save(graph, path)


DEPTH_WEIGHTS = (0.5, 0.25, 0.125)  # per normalised R, G, B plane
DEPTH_BIAS = 2.0


def depth_anything(path, h=392, w=518):
    inits = [_const("w", np.array(DEPTH_WEIGHTS, np.float32).reshape(1, 3, 1, 1)), _const("b", [DEPTH_BIAS]),
             numpy_helper.from_array(np.array([1, h, w], np.int64), "shape")]
    nodes = [helper.make_node("Conv", ["image", "w", "b"], ["d4"], kernel_shape=[1, 1]),
             helper.make_node("Relu", ["d4"], ["r4"]),
             helper.make_node("Reshape", ["r4", "shape"], ["depth"])]
    graph = helper.make_graph(nodes, "fake_depth_anything",
                              [helper.make_tensor_value_info("image", TensorProto.FLOAT, [1, 3, h, w])],
                              [helper.make_tensor_value_info("depth", TensorProto.FLOAT, [1, h, w])], inits)
    _save(graph, path)


CLIP_MEAN = np.array([0.48145466, 0.4578275, 0.40821073])
CLIP_STD = np.array([0.26862954, 0.26130258, 0.27577711])
CLIP_DIM = 8


def clip(path, text_path):
    proj = np.zeros((3, CLIP_DIM), np.float32)
    proj[0, 0] = proj[1, 1] = proj[2, 2] = 1.0
    inits = [_const("proj", proj)]
    nodes = [helper.make_node("GlobalAveragePool", ["image"], ["pooled"]),
             helper.make_node("Flatten", ["pooled"], ["flat"], axis=1),
             helper.make_node("MatMul", ["flat", "proj"], ["embedding"])]
    graph = helper.make_graph(nodes, "fake_clip_image",
                              [helper.make_tensor_value_info("image", TensorProto.FLOAT, ["B", 3, 224, 224])],
                              [helper.make_tensor_value_info("embedding", TensorProto.FLOAT, ["B", CLIP_DIM])], inits)
    _save(graph, path)
    text = []
    for rgb in ((0, 1, 0), (0, 0, 1)):  # 'floor' = pure green, 'rug' = pure blue
        e = np.zeros(CLIP_DIM)
        e[:3] = (np.array(rgb) - CLIP_MEAN) / CLIP_STD
        text.append(e / np.linalg.norm(e))
    np.save(text_path, np.array(text, np.float32))


def superpoint(path):
    sw = np.zeros((65, 1, 8, 8), np.float32)
    for k in range(64):
        sw[k, 0, k // 8, k % 8] = 20.0
    sb = np.zeros(65, np.float32)
    sb[64] = 10.0  # dustbin: a cell with no pixel brighter than 0.5 has no keypoint
    dw = np.random.default_rng(7).standard_normal((256, 1, 8, 8)).astype(np.float32)
    inits = [_const("sw", sw), _const("sb", sb), _const("dw", dw)]
    nodes = [helper.make_node("Conv", ["image", "sw", "sb"], ["scores"], strides=[8, 8], kernel_shape=[8, 8]),
             helper.make_node("Conv", ["image", "dw"], ["descriptors"], strides=[8, 8], kernel_shape=[8, 8])]
    graph = helper.make_graph(nodes, "fake_superpoint",
                              [helper.make_tensor_value_info("image", TensorProto.FLOAT, [1, 1, "H", "W"])],
                              [helper.make_tensor_value_info("scores", TensorProto.FLOAT, [1, 65, "h", "w"]),
                               helper.make_tensor_value_info("descriptors", TensorProto.FLOAT, [1, 256, "h", "w"])],
                              inits)
    _save(graph, path)


def lightglue(path):
    inits = [_const("ten", [10.0]), _const("zero", [0.0])]
    nodes = [helper.make_node("Transpose", ["desc1"], ["d1t"], perm=[0, 2, 1]),
             helper.make_node("MatMul", ["desc0", "d1t"], ["sim"]),
             helper.make_node("Transpose", ["kpts1"], ["k1t"], perm=[0, 2, 1]),
             helper.make_node("MatMul", ["kpts0", "k1t"], ["kk"]),
             helper.make_node("Mul", ["kk", "zero"], ["kk0"]),
             helper.make_node("Add", ["sim", "kk0"], ["sim2"]),
             helper.make_node("Mul", ["sim2", "ten"], ["sim10"]),
             helper.make_node("Sub", ["sim10", "ten"], ["scores"])]
    inputs = [helper.make_tensor_value_info("kpts0", TensorProto.FLOAT, [1, "N", 2]),
              helper.make_tensor_value_info("kpts1", TensorProto.FLOAT, [1, "M", 2]),
              helper.make_tensor_value_info("desc0", TensorProto.FLOAT, [1, "N", 256]),
              helper.make_tensor_value_info("desc1", TensorProto.FLOAT, [1, "M", 256])]
    graph = helper.make_graph(nodes, "fake_lightglue", inputs,
                              [helper.make_tensor_value_info("scores", TensorProto.FLOAT, [1, "N", "M"])], inits)
    _save(graph, path)


# Global descriptor fixture: 16 channels of 1x1 weights over the normalised R, G, B planes;
# channels 0-2 pass R, G, B, channels 3-5 their negatives, the rest fixed random mixtures.
GLOBAL_WEIGHTS = np.concatenate([np.eye(3), -np.eye(3), np.random.default_rng(11).standard_normal((10, 3))])


def global_descriptor(path, out_name="descriptor", pooled=True, h=240, w=320):
    inits = [_const("w", GLOBAL_WEIGHTS.reshape(16, 3, 1, 1))]
    nodes = [helper.make_node("Conv", ["image", "w"], ["c"], kernel_shape=[1, 1]),
             helper.make_node("Relu", ["c"], ["r" if pooled else out_name])]
    if pooled:
        nodes += [helper.make_node("GlobalAveragePool", ["r"], ["p"]),
                  helper.make_node("Flatten", ["p"], [out_name], axis=1)]
    shape = [1, 16] if pooled else [1, 16, h, w]
    graph = helper.make_graph(nodes, "fake_global_descriptor",
                              [helper.make_tensor_value_info("image", TensorProto.FLOAT, [1, 3, h, w])],
                              [helper.make_tensor_value_info(out_name, TensorProto.FLOAT, shape)], inits)
    _save(graph, path)


def broadcast(path):
    inits = [_const("w", np.arange(8)), _const("b", np.ones(8))]
    nodes = [helper.make_node("Relu", ["x"], ["r"]), helper.make_node("Mul", ["r", "w"], ["m"]),
             helper.make_node("Add", ["m", "b"], ["y"])]
    graph = helper.make_graph(nodes, "broadcast", [helper.make_tensor_value_info("x", TensorProto.FLOAT, [1, 5, 8])],
                              [helper.make_tensor_value_info("y", TensorProto.FLOAT, [1, 5, 8])], inits)
    _save(graph, path)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_test_models.py OUT_DIR")
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    fastsam(os.path.join(out, "fastsam.onnx"))
    fastsam(os.path.join(out, "fastsam_names.onnx"), out_names=("out0", "out1"))
    fastsam(os.path.join(out, "fastsam_shape.onnx"), n_protos=16)
    depth_anything(os.path.join(out, "depth_anything.onnx"))
    clip(os.path.join(out, "clip_image.onnx"), os.path.join(out, "clip_text.npy"))
    superpoint(os.path.join(out, "superpoint.onnx"))
    lightglue(os.path.join(out, "lightglue.onnx"))
    broadcast(os.path.join(out, "broadcast.onnx"))
    global_descriptor(os.path.join(out, "global_descriptor.onnx"))
    global_descriptor(os.path.join(out, "global_descriptor_names.onnx"), out_name="embedding")
    global_descriptor(os.path.join(out, "global_descriptor_shape.onnx"), pooled=False)


if __name__ == "__main__":
    main()
