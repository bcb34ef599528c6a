#pragma once
// Owning device allocation (plain cudaMalloc, METHOD.md) with host copies.
#include <cuda_runtime.h>

#include <cstddef>
#include <new>
#include <string>
#include <vector>

#include "gpu/cuda_check.hpp"

namespace rbc::gpu {

// cudaMalloc found no room: a std::bad_alloc, so that `rbcrheo run` reports it as a host
// allocation that fails (core/memory/memory_check.hpp, docs/memory.md) and not as a CUDA error.
class DeviceOutOfMemory : public std::bad_alloc {
 public:
  explicit DeviceOutOfMemory(std::size_t bytes)
      : what_("cudaMalloc of " + std::to_string(bytes) + " bytes: out of device memory") {}
  const char* what() const noexcept override { return what_.c_str(); }

 private:
  std::string what_;
};

template <class T>
class DeviceBuffer {
 public:
  DeviceBuffer() = default;
  explicit DeviceBuffer(std::size_t n) { resize(n); }
  DeviceBuffer(const DeviceBuffer&) = delete;
  DeviceBuffer& operator=(const DeviceBuffer&) = delete;
  DeviceBuffer(DeviceBuffer&& o) noexcept : p_(o.p_), n_(o.n_) { o.p_ = nullptr, o.n_ = 0; }
  DeviceBuffer& operator=(DeviceBuffer&& o) noexcept {
    std::swap(p_, o.p_);
    std::swap(n_, o.n_);
    return *this;
  }
  ~DeviceBuffer() { if (p_) cudaFree(p_); }

  void resize(std::size_t n) {
    if (n == n_) return;
    if (p_) RBC_CUDA_CHECK(cudaFree(p_));
    p_ = nullptr;
    n_ = n;
    if (!n) return;
    const cudaError_t e = cudaMalloc(&p_, n * sizeof(T));
    if (e == cudaErrorMemoryAllocation) {
      (void)cudaGetLastError();  // clear it: the context stays usable
      p_ = nullptr;
      n_ = 0;
      throw DeviceOutOfMemory(n * sizeof(T));
    }
    RBC_CUDA_CHECK(e);
  }
  void clear() { resize(0); }
  void upload(const std::vector<T>& h) {
    resize(h.size());
    if (n_) RBC_CUDA_CHECK(cudaMemcpy(p_, h.data(), n_ * sizeof(T), cudaMemcpyHostToDevice));
  }
  void download(std::vector<T>& h) const {
    h.resize(n_);
    if (n_) RBC_CUDA_CHECK(cudaMemcpy(h.data(), p_, n_ * sizeof(T), cudaMemcpyDeviceToHost));
  }
  T* data() { return p_; }
  const T* data() const { return p_; }
  std::size_t size() const { return n_; }
  bool empty() const { return n_ == 0; }
  void swap(DeviceBuffer& o) { std::swap(p_, o.p_), std::swap(n_, o.n_); }

 private:
  T* p_ = nullptr;
  std::size_t n_ = 0;
};

}  // namespace rbc::gpu
