#include "core/memory/memory_check.hpp"

#include <sys/resource.h>

#include <cstdlib>

#include "core/input_error.hpp"

namespace rbc::memory {

namespace {

std::string limit_text(const MemoryLimit& l) {
  std::string t = format_bytes(l.available()) + " is available (" + l.name + ": " + format_bytes(l.limit);
  if (l.in_use > 0) t += ", " + format_bytes(l.in_use) + " of it in use";
  return t + ")";
}

// "the scene needs about 128.0 GB of host memory (--backend cpu: ...), and 4.00 GB is available (...)"
std::string need_text(const MemoryEstimate& e, const MemoryCounts& c, const MemoryVerdict& v, double extra) {
  std::string t = "the scene needs about " + format_bytes(e.total) + " of " + (e.device ? "device" : "host") +
                  " memory (--backend " + e.backend + ": " + describe_estimate(e, c) + "; docs/memory.md)";
  if (v.tightest && v.tightest->address_space && extra > 0)
    t += " and " + format_bytes(extra) + " of address space for the threads' stacks";
  return t + ", and " + limit_text(*v.tightest);
}

const char* kRemedy =
    "allowed: a scene whose estimate is below what is available: lower domain.a0_nodes, a smaller box, fewer "
    "cells (cells.count or cells.phi) or a coarser cells.mesh_level, or a machine (or --backend) with more memory";

}  // namespace

bool refuse_by_environment() {
  const char* v = std::getenv("RBCRHEO_MEMORY_CHECK");
  if (!v || std::string(v) == "refuse") return true;
  if (std::string(v) == "warn") return false;
  throw InputError(std::string("environment variable RBCRHEO_MEMORY_CHECK = \"") + v +
                   "\": allowed refuse (the default) or warn (docs/memory.md)");
}

double thread_stack_bytes() {
  rlimit r{};
  if (getrlimit(RLIMIT_STACK, &r) == 0 && r.rlim_cur != RLIM_INFINITY) return static_cast<double>(r.rlim_cur);
  return 8.0 * (1 << 20);
}

MemoryVerdict judge(double need, double address_space_extra, const std::vector<MemoryLimit>& limits) {
  MemoryVerdict v;
  double best_room = 0;
  for (const MemoryLimit& l : limits) {
    const double n = need + (l.address_space ? address_space_extra : 0.0);
    const double room = l.available() - n;  // the limit with the least room decides
    if (!v.tightest || room < best_room) {
      v.tightest = l;
      v.need = n;
      best_room = room;
    }
  }
  if (!v.tightest) return v;
  v.fits = v.need <= v.tightest->available();
  v.close = v.fits && v.need > kWarnFraction * v.tightest->available();
  return v;
}

std::vector<std::string> check_memory(const scene::Scene& s, const LatticeUnits& u, const std::string& backend,
                                      int threads, const std::vector<MemoryLimit>& host,
                                      const std::vector<MemoryLimit>& device) {
  const MemoryCounts c = memory_counts(s, u);
  std::vector<std::string> refusals, warnings;
  auto consider = [&](const MemoryEstimate& e, const std::vector<MemoryLimit>& limits, double extra) {
    const MemoryVerdict v = judge(e.total - e.program, extra, limits);  // the program is resident already
    if (!v.tightest) return;
    if (!v.fits) refusals.push_back(need_text(e, c, v, extra));
    if (v.close)
      warnings.push_back("memory: " + need_text(e, c, v, extra) + ": within " +
                         std::to_string(static_cast<int>(100 * (1 - kWarnFraction) + 0.5)) +
                         "% of the limit, the run may fail to allocate or be killed");
  };
  const double stacks = (threads > 1 ? threads - 1 : 0) * thread_stack_bytes();
  consider(host_memory_estimate(c, backend), host, stacks);
  if (!device.empty()) consider(device_memory_estimate(c, s.spreading), device, 0);
  if (refusals.empty()) return warnings;
  std::string m = "not enough memory: ";
  for (std::size_t k = 0; k < refusals.size(); ++k) m += (k ? "; and " : "") + refusals[k];
  m += ". The need grows with " + driving_keys(s) + "; " + kRemedy;
  if (!refuse_by_environment()) {  // RBCRHEO_MEMORY_CHECK=warn: the user knows better
    warnings.push_back("memory (RBCRHEO_MEMORY_CHECK=warn, so the run goes on): " + m);
    return warnings;
  }
  throw InputError(m);
}

std::string allocation_failure_message(const scene::Scene& s, const LatticeUnits& u, const std::string& backend,
                                       const std::string& what_failed, const std::string& directory) {
  const MemoryCounts c = memory_counts(s, u);
  const MemoryEstimate h = host_memory_estimate(c, backend);
  std::string m = "out of memory: an allocation failed (" + what_failed + ") although the estimate of " +
                  format_bytes(h.total) + " of host memory (--backend " + backend + ": " + describe_estimate(h, c) +
                  ")";
  if (backend == "gpu") {
    const MemoryEstimate d = device_memory_estimate(c, s.spreading);
    m += " and " + format_bytes(d.total) + " of device memory (" + describe_estimate(d, c) + ")";
  }
  return m + " fitted when the run started (docs/memory.md): another process took memory since, or the run needs "
             "more than the estimate. " + directory + ". The need grows with " + driving_keys(s) + "; " + kRemedy;
}

}  // namespace rbc::memory
