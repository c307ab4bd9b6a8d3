#pragma once
// The shape of an operation as the driver (driver/run_batch.hpp) sees it.
#include <cstddef>

namespace rigidbatch::detail {

// inputs/outputs: planes per element; uniforms: scalars shared by the whole batch, broadcast into
// registers once (e.g. the one rotation applied to a whole cloud). An operation derives from
// op_shape and adds
//   template <class B> RB_KERNEL static void apply(const B* in, const B* uniform, B* out);
template <std::size_t In, std::size_t Out, std::size_t Uniform = 0>
struct op_shape {
  static constexpr std::size_t inputs = In, outputs = Out, uniforms = Uniform;
};

// Tag for an operation that maps one xyz point by q = A p + b, with A row-major in uniforms 0-8
// and b in uniforms 9-11 (b = -0, the exact additive identity, when there are only 9), computed
// lane by lane as fma(A[c][0], x, fma(A[c][1], y, fma(A[c][2], z, b[c]))). The driver runs arrays
// of xyz structs through such an operation in their own layout (driver/affine_structs.hpp),
// bit-identical to the SoA kernel.
struct affine_xyz {};

// Tag for an operation whose outputs are its inputs (a layout conversion): the driver moves
// arrays of structs straight to and from SoA planes without running a kernel.
struct plane_copy {};

}  // namespace rigidbatch::detail
