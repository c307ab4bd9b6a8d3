#pragma once
// SSE2: the x86-64 baseline, compiled with the default flags.
#define RB_ISA sse2
#include "simd/xsimd.hpp"
namespace rigidbatch::detail {
using isa_arch = xsimd::sse2;
}
