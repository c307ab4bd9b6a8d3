#pragma once
// AVX2 + FMA (-mavx2 -mfma).
#define RB_ISA avx2
#include "simd/xsimd.hpp"
namespace rigidbatch::detail {
using isa_arch = xsimd::fma3<xsimd::avx2>;
}
