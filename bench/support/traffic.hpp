#pragma once
// The data movement of an operation with nothing else: every input plane loaded and every output
// plane stored, with the widest vectors this CPU has (AVX-512 or AVX2, else SSE2), on the
// operation's own batches. A kernel's time over this floor says how much of it is arithmetic
// and how much the memory system (L1, L2, L3 or DRAM, by the batch's size) would take anyway.
#include <cstddef>
#include <string>

namespace rigidbatch::bench {

// out[k][i] = in[0][i] + ... + in[ni-1][i] (+ k), for k < no and i < n; n a multiple of 16.
// Outputs of 8 MiB and more on 64-byte-aligned planes are streamed, as the library streams them.
template <class T>
void move_planes(const T* const* in, std::size_t ni, T* const* out, std::size_t no, std::size_t n);

// The instruction set move_planes uses here, for the row's name.
std::string move_planes_isa();

}  // namespace rigidbatch::bench
