#pragma once
// Scalar reference for the grasp map: F_o = sum_i Ad_{g_oc_i^-1}^T F_c_i, from the 6x6 adjoint of
// each contact pose's inverse (no block shortcuts: those are the batch kernel's business).
// Templated on the scalar; the oracle of the grasp tests.
#include <vector>

#include "rigidbatch/reference/se3.hpp"

namespace rigidbatch::reference {

template <class T>
Vec6<T> grasp_wrench(const std::vector<Pose<T>>& g_oc, const std::vector<Vec6<T>>& F_c) {
  Vec6<T> F = Vec6<T>::Zero();
  for (std::size_t i = 0; i < g_oc.size(); ++i) F += se3_adjoint(se3_inverse(g_oc[i])).transpose() * F_c[i];
  return F;
}

}  // namespace rigidbatch::reference
