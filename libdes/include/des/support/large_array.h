#pragma once
// Large arrays backed by huge pages, part of the platform module (platform.h). Arrays of
// 10^6 to 10^8 entries are filled once, front to back, and on a virtual machine their
// 4 KiB page faults can cost more than the filling; asking for 2 MiB pages before the
// first touch removes most of them. O(1) advice, plus the copy of a reserve.

#include <cstddef>
#include <iterator>
#include <vector>

namespace des {

/// Asks the system to back [data, data + bytes) with huge pages, before it is first
/// touched, when it spans several of them and the tuning switch is on. A hint only:
/// without effect on small ranges, outside Linux, or when the kernel declines. Whether
/// the advice was given and taken.
bool advise_large_array(void* data, std::size_t bytes);

/// `vector.reserve(count)` into fresh storage advised as by advise_large_array before
/// the elements move in.
template <class T>
void reserve_large(std::vector<T>& vector, std::size_t count) {
  if (count <= vector.capacity()) return;
  std::vector<T> bigger;
  bigger.reserve(count);
  advise_large_array(bigger.data(), bigger.capacity() * sizeof(T));
  bigger.insert(bigger.end(), std::make_move_iterator(vector.begin()),
                std::make_move_iterator(vector.end()));
  vector.swap(bigger);
}

/// `std::vector<T>(count, value)` in storage advised as by advise_large_array.
template <class T>
std::vector<T> large_vector(std::size_t count, const T& value = T()) {
  std::vector<T> vector;
  reserve_large(vector, count);
  vector.assign(count, value);
  return vector;
}

}  // namespace des
