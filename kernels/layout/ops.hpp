#pragma once
// Layout conversions as operations: a K-plane copy. Run through the driver's staged path, a copy
// from strided (array-of-structs) planes to SoA planes, or back, is a deinterleave/interleave.
#include "driver/op_shape.hpp"
#include "simd/math.hpp"

namespace rigidbatch::detail {

template <std::size_t K>
struct copy_op : op_shape<K, K>, plane_copy {
  template <class B>
  RB_KERNEL static void apply(const B* in, const B*, B* out) {
    RB_UNROLL for (std::size_t k = 0; k < K; ++k) out[k] = in[k];
  }
};

}  // namespace rigidbatch::detail
