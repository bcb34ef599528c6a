#pragma once
// The check `rbcrheo run` and `resume` make before anything is allocated or written
// (docs/memory.md, "The check"): the estimate of core/memory/memory_model.hpp against the
// tightest limit of core/memory/available_memory.hpp, on the host and, with --backend gpu, on
// the device. A need above what is available is bad input (InputError, exit 2) naming the need,
// the limit and the scene keys the need grows with; a need within 10% of it is a warning.
#include <optional>
#include <string>
#include <vector>

#include "core/memory/available_memory.hpp"
#include "core/memory/memory_model.hpp"

namespace rbc::memory {

inline constexpr double kWarnFraction = 0.9;  // a need above 90% of what is available warns

struct MemoryVerdict {
  bool fits = true;
  bool close = false;                  // fits, but within 10% of the limit
  std::optional<MemoryLimit> tightest;  // the limit that decides (none known: fits)
  double need = 0;                     // what is compared with tightest->available() [bytes]
};

// need [bytes] against every limit; an address-space limit also carries address_space_extra.
MemoryVerdict judge(double need, double address_space_extra, const std::vector<MemoryLimit>& limits);

// The host's limits and, when given, the device's (one MemoryLimit: cudaMemGetInfo's free
// memory). Throws InputError when the scene does not fit; returns the warnings (within 10%).
// threads: the OpenMP threads of the run (their stacks count against RLIMIT_AS).
std::vector<std::string> check_memory(const scene::Scene& s, const LatticeUnits& u, const std::string& backend,
                                      int threads, const std::vector<MemoryLimit>& host,
                                      const std::vector<MemoryLimit>& device);

// The message of an allocation that failed anyway (std::bad_alloc, or the device's) during
// `rbcrheo run` or `resume`, with the same figures: what failed, the estimates, what became of the
// run directory. A runtime failure (exit 1, docs/memory.md): the check had found room.
std::string allocation_failure_message(const scene::Scene& s, const LatticeUnits& u, const std::string& backend,
                                       const std::string& what_failed, const std::string& directory);

// RBCRHEO_MEMORY_CHECK: unset or "refuse" (true), or "warn" (false: a scene that does not fit only
// warns, for a limit that does not bind, e.g. memory the system would free by swapping). InputError
// for any other value.
bool refuse_by_environment();

// Bytes of one thread's stack (RLIMIT_STACK, 8 MiB where unlimited): libgomp's default.
double thread_stack_bytes();

}  // namespace rbc::memory
