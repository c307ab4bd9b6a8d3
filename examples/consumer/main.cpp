// Rotates a small batch with rigidbatch through the installed package and checks the result.
#include <cmath>
#include <cstdio>

#include <rigidbatch/rigidbatch.hpp>

int main() {
  const std::size_t n = 1000;
  rigidbatch::vec3_batch<float> phi(n), back(n);
  for (std::size_t i = 0; i < n; ++i) {
    phi(i, 0) = 0.001f * static_cast<float>(i);
    phi(i, 1) = -0.5f;
    phi(i, 2) = 0.25f;
  }
  rigidbatch::rot3_batch<float> R(n);
  rigidbatch::so3_exp(phi, R);
  rigidbatch::so3_log(R, back);

  float worst = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 3; ++k) worst = std::fmax(worst, std::fabs(back(i, k) - phi(i, k)));
  std::printf("rigidbatch %s: log(exp(phi)) max error %g on %zu elements\n",
              rigidbatch::active_isa().c_str(), worst, n);
  return worst < 1e-5f ? 0 : 1;
}
