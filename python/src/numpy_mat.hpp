#pragma once
// cv::Mat ↔ numpy without copies where possible, for every binding that passes images.
// - matFromArray: a Mat header over the array's memory (no copy) when the array is
//   C-contiguous in native byte order; otherwise over such a copy (big-endian arrays are
//   converted, not reinterpreted). `keep`, when given, holds whichever array the Mat points
//   into; the Mat is valid while that (or the array) lives: use it within the bound call. At most kMaxImagePixels pixels.
// - arrayFromMat: a numpy array over the Mat's pixels (no copy when the Mat is
//   continuous), owning a Mat reference through a capsule, so the pixels live as long
//   as the array does.
// Shapes: (H, W) for one channel, (H, W, C) for C in 2..4; dtypes bool/uint8, int8,
// uint16, int16, int32, float32, float64. Anything else raises tango.Error.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <opencv2/core/mat.hpp>
#include <string>

#include "core/error.hpp"
#include "core/image_io.hpp"

namespace tango::py_bind {
namespace py = pybind11;

inline int cvDepthOfDtype(const py::dtype& dt, const char* what) {
  const char kind = dt.kind();
  const auto size = dt.itemsize();
  if (kind == 'b' || (kind == 'u' && size == 1)) return CV_8U;
  if (kind == 'i' && size == 1) return CV_8S;
  if (kind == 'u' && size == 2) return CV_16U;
  if (kind == 'i' && size == 2) return CV_16S;
  if (kind == 'i' && size == 4) return CV_32S;
  if (kind == 'f' && size == 4) return CV_32F;
  if (kind == 'f' && size == 8) return CV_64F;
  fail("{}: numpy dtype '{}' is not supported (expected bool, uint8, int8, uint16, int16, int32, float32 or float64)",
       what, py::str(static_cast<const py::handle&>(dt)).cast<std::string>());
}

inline py::dtype dtypeOfCvDepth(int depth) {
  switch (depth) {
    case CV_8U: return py::dtype::of<std::uint8_t>();
    case CV_8S: return py::dtype::of<std::int8_t>();
    case CV_16U: return py::dtype::of<std::uint16_t>();
    case CV_16S: return py::dtype::of<std::int16_t>();
    case CV_32S: return py::dtype::of<std::int32_t>();
    case CV_32F: return py::dtype::of<float>();
    case CV_64F: return py::dtype::of<double>();
    default: fail("cv::Mat of depth {} has no numpy dtype", depth);
  }
}

// `obj` as a numpy array; TypeError (not RuntimeError) naming `what` if it is none.
inline py::array asArray(const py::handle& obj, const char* what) {
  if (!py::isinstance<py::array>(obj))
    throw py::type_error(fmt::format("{}: expected a numpy array, got {}", what,
                                     py::str(obj.get_type().attr("__name__")).cast<std::string>()));
  return py::reinterpret_borrow<py::array>(obj);
}

inline cv::Mat matFromArray(const py::array& array, const char* what, py::object* keep = nullptr) {
  require(array.ndim() == 2 || array.ndim() == 3, "{}: array of {} dimensions: expected (H, W) or (H, W, C)", what,
          array.ndim());
  const int channels = array.ndim() == 3 ? static_cast<int>(array.shape(2)) : 1;
  require(channels >= 1 && channels <= 4, "{}: array with {} channels: expected 1 to 4", what, channels);
  require(array.shape(0) > 0 && array.shape(1) > 0, "{}: empty array of shape ({}, {})", what, array.shape(0),
          array.shape(1));
  // Checked before any copy: a zero-stride view (np.broadcast_to) can describe far more
  // pixels than memory holds, and cv::Mat sizes are ints.
  require(array.shape(0) <= kMaxImagePixels && array.shape(1) <= kMaxImagePixels &&
              static_cast<long long>(array.shape(0)) * array.shape(1) <= kMaxImagePixels,
          "{}: array of {} x {} pixels: expected at most {} pixels", what, array.shape(0), array.shape(1),
          kMaxImagePixels);
  const int depth = cvDepthOfDtype(array.dtype(), what);
  // Non-native byte order would be read as garbage (a big-endian float as another number).
  const bool native = array.dtype().attr("isnative").cast<bool>();
  const bool c_contiguous = (array.flags() & py::array::c_style) != 0;
  py::array contiguous = array;
  if (!c_contiguous || !native) {
    require(keep != nullptr, "{}: array is not C-contiguous in native byte order: pass np.ascontiguousarray(a, "
            "dtype=a.dtype.newbyteorder('='))", what);
    // numpy makes the copy; a failure raises its own Python exception (MemoryError).
    contiguous = py::module_::import("numpy").attr("ascontiguousarray")(
        array, array.dtype().attr("newbyteorder")("=")).cast<py::array>();
    *keep = contiguous;
  } else if (keep != nullptr) {
    *keep = array;  // the caller's array may be a temporary of its own (a converted or reshaped view)
  }
  invariant(contiguous && contiguous.ndim() == array.ndim() && (contiguous.flags() & py::array::c_style) &&
                contiguous.dtype().attr("isnative").cast<bool>(),
            "{}: numpy returned no C-contiguous native copy", what);
  return cv::Mat(static_cast<int>(contiguous.shape(0)), static_cast<int>(contiguous.shape(1)),
                 CV_MAKETYPE(depth, channels), const_cast<void*>(contiguous.data()));
}

inline py::array arrayFromMat(const cv::Mat& mat) {
  require(!mat.empty(), "cannot convert an empty cv::Mat to numpy");
  require(mat.dims == 2, "cv::Mat with {} dimensions: expected 2", mat.dims);
  auto* owned = new cv::Mat(mat.isContinuous() ? mat : mat.clone());  // shares the pixels, no copy
  py::capsule owner(owned, [](void* p) { delete static_cast<cv::Mat*>(p); });
  const auto elem = static_cast<py::ssize_t>(owned->elemSize1());
  const auto ch = static_cast<py::ssize_t>(owned->channels());
  const auto row = static_cast<py::ssize_t>(owned->step[0]);
  if (ch == 1)
    return py::array(dtypeOfCvDepth(owned->depth()), {py::ssize_t{owned->rows}, py::ssize_t{owned->cols}},
                     {row, elem * ch}, owned->data, owner);
  return py::array(dtypeOfCvDepth(owned->depth()), {py::ssize_t{owned->rows}, py::ssize_t{owned->cols}, ch},
                   {row, elem * ch, elem}, owned->data, owner);
}

// arrayFromMat, or None for an empty Mat.
inline py::object arrayOrNone(const cv::Mat& mat) {
  return mat.empty() ? py::object(py::none()) : py::object(arrayFromMat(mat));
}

}  // namespace tango::py_bind
