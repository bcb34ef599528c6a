#pragma once
// What the host can still give this process (docs/memory.md, "The check"): every limit that
// applies, and how much of it is in use already.
//   MemAvailable (/proc/meminfo)       memory the kernel can hand out without swapping
//   cgroup v2 memory.max               minus memory.current (less its reclaimable inactive_file
//                                      page cache), at the process's cgroup and each parent
//   cgroup v1 memory.limit_in_bytes    minus memory.usage_in_bytes (less total_inactive_file)
//   RLIMIT_AS (`ulimit -v`)            minus the address space in use (VmSize, /proc/self/status)
//   RBCRHEO_MEMORY_LIMIT_BYTES         a limit set by hand (tests; a job that knows its share)
// The tightest one decides (core/memory/memory_check.hpp).
#include <optional>
#include <string>
#include <vector>

namespace rbc::memory {

struct MemoryLimit {
  std::string name;         // where it comes from, e.g. "RLIMIT_AS (ulimit -v)"
  double limit = 0;         // the limit itself [bytes]
  double in_use = 0;        // what counts against it already [bytes]
  bool address_space = false;  // counts reserved virtual memory (thread stacks) too: RLIMIT_AS
  double available() const { return limit > in_use ? limit - in_use : 0.0; }
};

// Every limit of this process, read now (those the system does not have are left out).
std::vector<MemoryLimit> host_memory_limits();

// The environment's limit in bytes: nothing when the variable is unset; InputError naming the
// variable, its value and the allowed range when it is not a whole number of bytes >= 1.
std::optional<MemoryLimit> environment_limit(const char* variable);

// ---- the readers, on text and directories of the same layout (tests use fixtures) ----
// MemAvailable of a /proc/meminfo text [bytes].
std::optional<double> meminfo_available(const std::string& meminfo);
// A "Name:  123 kB" field of a /proc/self/status text [bytes].
std::optional<double> status_bytes(const std::string& status, const std::string& field);
// The tightest memory cgroup of a /proc/self/cgroup text under the cgroup file-system root
// (normally /sys/fs/cgroup): v2 (the "0::" line) and v1 (the "memory" controller's line, mounted
// at root/memory), the process's cgroup and each parent up to the root.
std::optional<MemoryLimit> cgroup_limit(const std::string& proc_self_cgroup, const std::string& root);

}  // namespace rbc::memory
