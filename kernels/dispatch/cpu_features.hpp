#pragma once
// What this CPU and its operating system support (baseline code).
namespace rigidbatch::detail {

struct cpu_features {
  bool sse4_2 = false;
  bool avx2_fma = false;  // AVX2 + FMA, with YMM state enabled by the OS
  bool avx512 = false;    // AVX-512 F/CD/DQ/BW/VL, with ZMM and opmask state enabled by the OS
};

const cpu_features& detect_cpu_features();

}  // namespace rigidbatch::detail
