#pragma once
// The quaternion and Euler-angle operations as the driver sees them.
#include "driver/op_shape.hpp"
#include "simd/math.hpp"

namespace rigidbatch::detail {
}  // namespace rigidbatch::detail
