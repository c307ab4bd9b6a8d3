#pragma once
// The peer rows' loop: a plain loop over array-of-structs data (std::vector of Eigen types), as a
// user holding such arrays would write it, prepared from the SoA input outside the timing.
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "support/harness.hpp"

namespace rigidbatch::bench {

// run(): out[i] = step(in[i]) for every element; result(): out written back as SoA by to_soa.
template <class T, std::size_t KO, class In, class Out, class Step, class Export>
peer_loop<T, KO> aos_loop(std::vector<In> in, Step step, Export to_soa) {
  auto data = std::make_shared<std::pair<std::vector<In>, std::vector<Out>>>(std::move(in), std::vector<Out>());
  data->second.resize(data->first.size());
  return {[data, step] {
            const In* x = data->first.data();
            Out* y = data->second.data();
            for (std::size_t i = 0, n = data->first.size(); i < n; ++i) y[i] = step(x[i]);
          },
          [data, to_soa](soa_batch<T, KO>& out) {
            for (std::size_t i = 0; i < data->second.size(); ++i) to_soa(out, i, data->second[i]);
          }};
}

}  // namespace rigidbatch::bench
