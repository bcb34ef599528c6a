#include "core/memory/available_memory.hpp"

#include <sys/resource.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/input_error.hpp"

namespace rbc::memory {

namespace fs = std::filesystem;

namespace {

std::optional<std::string> read_text(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return std::nullopt;
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

// The first number of a file (cgroup files hold one; "max" means none).
std::optional<double> read_number(const fs::path& p) {
  const auto t = read_text(p);
  if (!t || t->compare(0, 3, "max") == 0) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(t->c_str(), &end);
  if (end == t->c_str()) return std::nullopt;
  return v;
}

// "key value" lines of a memory.stat file.
double stat_value(const fs::path& p, const std::string& key) {
  const auto t = read_text(p);
  if (!t) return 0;
  std::istringstream in(*t);
  std::string k;
  double v = 0;
  while (in >> k >> v)
    if (k == key) return v;
  return 0;
}

// cgroup v1 writes an unlimited limit as a huge number near 2^63.
constexpr double kUnlimitedV1 = 4.0e18;

// One cgroup directory's limit, v2 or v1 file names.
std::optional<MemoryLimit> cgroup_dir_limit(const fs::path& dir, bool v2) {
  const auto max = read_number(dir / (v2 ? "memory.max" : "memory.limit_in_bytes"));
  if (!max || *max >= kUnlimitedV1) return std::nullopt;
  const auto current = read_number(dir / (v2 ? "memory.current" : "memory.usage_in_bytes"));
  if (!current) return std::nullopt;
  // Page cache the kernel reclaims before it refuses memory does not count (as `docker stats`).
  const double inactive = stat_value(dir / "memory.stat", v2 ? "inactive_file" : "total_inactive_file");
  MemoryLimit l;
  l.name = std::string(v2 ? "cgroup memory.max (" : "cgroup memory.limit_in_bytes (") + dir.string() + ")";
  l.limit = *max;
  l.in_use = *current > inactive ? *current - inactive : 0.0;
  return l;
}

// The tightest limit of dir and its parents up to base.
std::optional<MemoryLimit> walk_up(const fs::path& base, const std::string& path, bool v2) {
  std::optional<MemoryLimit> best;
  fs::path rel = fs::path(path).relative_path();
  for (;;) {
    const auto l = cgroup_dir_limit(base / rel, v2);
    if (l && (!best || l->available() < best->available())) best = l;
    if (rel.empty()) break;
    rel = rel.parent_path();
  }
  return best;
}

}  // namespace

std::optional<double> meminfo_available(const std::string& meminfo) { return status_bytes(meminfo, "MemAvailable"); }

std::optional<double> status_bytes(const std::string& status, const std::string& field) {
  std::istringstream in(status);
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, field.size() + 1, field + ":") != 0) continue;
    std::istringstream v(line.substr(field.size() + 1));
    double x = 0;
    std::string unit;
    if (!(v >> x)) return std::nullopt;
    v >> unit;
    return unit == "kB" ? 1024.0 * x : x;  // the kernel's "kB" is KiB
  }
  return std::nullopt;
}

std::optional<MemoryLimit> cgroup_limit(const std::string& proc_self_cgroup, const std::string& root) {
  std::optional<MemoryLimit> best;
  auto keep = [&](const std::optional<MemoryLimit>& l) {
    if (l && (!best || l->available() < best->available())) best = l;
  };
  std::istringstream in(proc_self_cgroup);
  std::string line;
  while (std::getline(in, line)) {  // "hierarchy-id:controllers:path"
    const auto a = line.find(':'), b = line.find(':', a + 1);
    if (a == std::string::npos || b == std::string::npos) continue;
    const std::string id = line.substr(0, a), controllers = line.substr(a + 1, b - a - 1), path = line.substr(b + 1);
    if (id == "0" && controllers.empty()) {
      keep(walk_up(root, path, true));
    } else {
      std::istringstream c(controllers);
      std::string name;
      while (std::getline(c, name, ','))
        if (name == "memory") keep(walk_up(fs::path(root) / "memory", path, false));
    }
  }
  return best;
}

std::optional<MemoryLimit> environment_limit(const char* variable) {
  const char* v = std::getenv(variable);
  if (!v) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const unsigned long long n = std::strtoull(v, &end, 10);
  if (*v == '\0' || *end != '\0' || errno != 0 || n < 1 || *v == '-')
    throw InputError(std::string("environment variable ") + variable + " = \"" + v +
                     "\": allowed a whole number of bytes >= 1 (docs/memory.md)");
  MemoryLimit l;
  l.name = variable;
  l.limit = static_cast<double>(n);
  return l;
}

std::vector<MemoryLimit> host_memory_limits() {
  std::vector<MemoryLimit> out;
  if (const auto t = read_text("/proc/meminfo"))
    if (const auto a = meminfo_available(*t)) out.push_back({"MemAvailable (/proc/meminfo)", *a, 0, false});
  if (const auto t = read_text("/proc/self/cgroup"))
    if (auto l = cgroup_limit(*t, "/sys/fs/cgroup")) out.push_back(*l);
  rlimit r{};
  if (getrlimit(RLIMIT_AS, &r) == 0 && r.rlim_cur != RLIM_INFINITY) {
    MemoryLimit l{"RLIMIT_AS (ulimit -v)", static_cast<double>(r.rlim_cur), 0, true};
    if (const auto t = read_text("/proc/self/status"))
      if (const auto vm = status_bytes(*t, "VmSize")) l.in_use = *vm;
    out.push_back(l);
  }
  if (auto l = environment_limit("RBCRHEO_MEMORY_LIMIT_BYTES")) out.push_back(*l);
  return out;
}

}  // namespace rbc::memory
