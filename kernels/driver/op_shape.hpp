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

}  // namespace rigidbatch::detail
