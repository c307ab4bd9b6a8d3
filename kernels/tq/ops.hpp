#pragma once
// The translation + quaternion pose operations as the driver sees them: a pose is 7 planes
// (tx ty tz qw qx qy qz), points 3.
#include "driver/op_shape.hpp"
#include "tq/algebra.hpp"
#include "tq/interpolate.hpp"

namespace rigidbatch::detail {

struct tq_compose_op : op_shape<14, 7> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { tq_compose(in, in + 7, out); }
};
struct tq_inverse_op : op_shape<7, 7> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { tq_inverse(in, out); }
};
struct tq_relative_op : op_shape<14, 7> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) { tq_relative(in, in + 7, out); }
};
// Inputs a (7), b (7), t (1).
struct tq_interpolate_op : op_shape<15, 7> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    tq_interpolate(in, in + 7, in[14], out);
  }
};
// One t (uniform) for every pair.
struct tq_interpolate_one_op : op_shape<14, 7, 1> {
  template <class B> RB_KERNEL static void apply(const B* in, const B* t, B* out) {
    tq_interpolate(in, in + 7, t[0], out);
  }
};
// Inputs g (7), point (3).
struct tq_transform_points_op : op_shape<10, 3> {
  template <class B> RB_KERNEL static void apply(const B* in, const B*, B* out) {
    tq_transform_point(in, in + 7, out);
  }
};

}  // namespace rigidbatch::detail
