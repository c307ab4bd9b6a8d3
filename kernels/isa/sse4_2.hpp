#pragma once
// SSE4.2 (-msse4.2): blendv, round and friends make xsimd's double sin/cos ~2.7x faster than SSE2.
#define RB_ISA sse4_2
#include "simd/xsimd.hpp"
namespace rigidbatch::detail {
using isa_arch = xsimd::sse4_2;
}
