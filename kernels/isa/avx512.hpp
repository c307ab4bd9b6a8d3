#pragma once
// AVX-512 F/CD/DQ/BW/VL + FMA.
#define RB_ISA avx512
#include "simd/xsimd.hpp"
namespace rigidbatch::detail {
using isa_arch = xsimd::avx512bw;
}
