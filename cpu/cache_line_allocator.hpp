#pragma once
// Allocator that aligns arrays to 64-byte cache lines, so the lattice rows start on a line and
// whole-vector non-temporal stores (cpu/simd_pack.hpp) can be used.
#include <cstddef>
#include <new>

namespace rbc::cpu {

template <class T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlign{64};
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlign)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, kAlign); }
  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const { return true; }
};

}  // namespace rbc::cpu
