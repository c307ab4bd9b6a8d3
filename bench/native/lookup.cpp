// The per-ISA peer objects by name (baseline code: it only compares strings and returns pointers).
#include <cstring>

#include "native/peers.hpp"

namespace rigidbatch::bench::native {

#define RB_ISA_ROW(name, arch, bytes, flags)          \
  const isa_peers<float>* isa_peers_f32_##name();  \
  const isa_peers<double>* isa_peers_f64_##name();
#include "built_isas.def"
#undef RB_ISA_ROW

template <>
const isa_peers<float>* peers_for<float>(const std::string& isa) {
#define RB_ISA_ROW(name, arch, bytes, flags) \
  if (isa == #name) return isa_peers_f32_##name();
#include "built_isas.def"
#undef RB_ISA_ROW
  return nullptr;
}

template <>
const isa_peers<double>* peers_for<double>(const std::string& isa) {
#define RB_ISA_ROW(name, arch, bytes, flags) \
  if (isa == #name) return isa_peers_f64_##name();
#include "built_isas.def"
#undef RB_ISA_ROW
  return nullptr;
}

template <class T>
peer_fn<T> find_peer(const std::string& isa, const std::string& op, const std::string& impl) {
  const isa_peers<T>* all = peers_for<T>(isa);
  if (!all) return nullptr;
  for (const peer<T>* p = all->peers; p->op; ++p)
    if (op == p->op && impl == p->impl) return p->run;
  return nullptr;
}
template peer_fn<float> find_peer<float>(const std::string&, const std::string&, const std::string&);
template peer_fn<double> find_peer<double>(const std::string&, const std::string&, const std::string&);

}  // namespace rigidbatch::bench::native
