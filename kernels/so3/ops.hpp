#pragma once
// The SO(3) operations as the driver sees them: plane counts and the register kernel to call.
#include "so3/log.hpp"
#include "so3/products.hpp"
#include "so3/rodrigues.hpp"
#include "driver/op_shape.hpp"

namespace rigidbatch::detail {

struct so3_exp_op : op_shape<3, 9> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { so3_exp(in, out); }
};
struct so3_log_op : op_shape<9, 3> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { so3_log(in, out); }
};
struct so3_compose_op : op_shape<18, 9> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { mat3_mul(in, in + 9, out); }
};
struct so3_inverse_op : op_shape<9, 9> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { mat3_transpose(in, out); }
};
struct so3_apply_op : op_shape<12, 3> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { mat3_apply(in, in + 9, out); }
};
// One rotation (uniform) for every point.
struct so3_apply_one_op : op_shape<3, 3, 9>, affine_xyz {
  template <class B> RB_KERNEL static void apply(const B* in, const B* R, B* out) { mat3_apply(R, in, out); }
};

}  // namespace rigidbatch::detail
