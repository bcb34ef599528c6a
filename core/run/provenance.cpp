#include "core/run/provenance.hpp"

#include <unistd.h>

#include <ctime>
#include <sstream>

#include "core/build_info.hpp"

namespace rbc::run {

namespace {
std::string& command_line_store() {
  static std::string s;
  return s;
}
std::string& device_store() {
  static std::string s;
  return s;
}
}  // namespace

void set_command_line(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
  command_line_store() = s;
}

void set_device_description(const std::string& d) { device_store() = d; }

std::string kernel_driver_version(const std::string& line) {
  const std::size_t k = line.find("Kernel Module");
  if (k == std::string::npos) return "";
  std::istringstream words(line.substr(k));
  for (std::string w; words >> w;)
    if (w.find('.') != std::string::npos && w.find_first_not_of("0123456789.") == std::string::npos) return w;
  return "";
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm u{};
  gmtime_r(&t, &u);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &u);
  return b;
}

Provenance current_provenance(const std::string& backend, int threads) {
  Provenance p;
  p.command_line = command_line_store();
  char host[256] = {0};
  if (gethostname(host, sizeof host - 1) == 0) p.host = host;
  p.backend = backend;
  p.device = backend == "gpu" ? device_store() : "host CPU";
  p.threads = threads;
  p.start_utc = utc_now();
  return p;
}

void write_provenance(analysis::JsonWriter& j, const Provenance& p) {
  const BuildInfo& b = build_info();
  j.key("provenance").begin_object();
  j.field("version", b.version).field("git", b.git).field("build_type", b.build_type).field("fp_policy", b.fp_policy);
  j.field("compiler", b.compiler).field("cuda", b.cuda);
  if (!p.command_line.empty()) j.field("command_line", p.command_line);
  j.field("host", p.host);
  if (p.threads > 0) j.field("threads", p.threads);
  if (!p.backend.empty()) j.field("backend", p.backend).field("device", p.device);
  j.field("start_utc", p.start_utc);
  if (!p.inputs.empty()) {
    j.key("inputs").begin_array();
    for (const auto& [file, crc] : p.inputs) {
      j.begin_object();
      j.field("file", file).field("crc32c", crc);
      j.end_object();
    }
    j.end_array();
  }
  j.end_object();
}

}  // namespace rbc::run
