// What the host can still give (core/memory/available_memory.hpp) on fixtures of /proc and the
// cgroup file systems, and the check's verdicts (core/memory/memory_check.hpp): the tightest
// limit decides, within 10% warns, above refuses, and RLIMIT_AS also carries the threads' stacks.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/input_error.hpp"
#include "core/memory/available_memory.hpp"
#include "core/memory/memory_check.hpp"

namespace fs = std::filesystem;
using rbc::memory::MemoryLimit;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("rbcrheo_mem_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
void put(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

}  // namespace

// The kernel's "kB" is KiB (proc(5)).
TEST(AvailableMemory, MeminfoAndStatusFieldsAreInKiB) {
  const std::string meminfo = "MemTotal:       24683728 kB\nMemFree:        23060000 kB\nMemAvailable:   23928472 kB\n";
  ASSERT_TRUE(rbc::memory::meminfo_available(meminfo));
  EXPECT_DOUBLE_EQ(*rbc::memory::meminfo_available(meminfo), 23928472.0 * 1024);
  EXPECT_FALSE(rbc::memory::meminfo_available("MemTotal: 1 kB\n"));
  const std::string status = "Name:\trbcrheo\nVmPeak:\t  251380 kB\nVmSize:\t  185844 kB\n";
  EXPECT_DOUBLE_EQ(*rbc::memory::status_bytes(status, "VmSize"), 185844.0 * 1024);
  EXPECT_FALSE(rbc::memory::status_bytes(status, "VmSwap"));
}

// cgroup v2: the process's cgroup and its parents; "max" is no limit; the tightest room decides;
// reclaimable inactive_file page cache does not count as in use.
TEST(AvailableMemory, CgroupV2TakesTheTightestAncestor) {
  const fs::path root = scratch("cg2");
  put(root / "job/step/memory.max", "max\n");
  put(root / "job/step/memory.current", "123\n");
  put(root / "job/memory.max", "1000000\n");
  put(root / "job/memory.current", "400000\n");
  put(root / "job/memory.stat", "anon 250000\nfile 150000\ninactive_file 100000\n");
  put(root / "memory.max", "5000000\n");  // the root's room (4,000,000) is larger: job decides
  put(root / "memory.current", "1000000\n");
  const auto l = rbc::memory::cgroup_limit("0::/job/step\n", root.string());
  ASSERT_TRUE(l);
  EXPECT_DOUBLE_EQ(l->limit, 1000000);
  EXPECT_DOUBLE_EQ(l->in_use, 400000 - 100000);
  EXPECT_DOUBLE_EQ(l->available(), 700000);
  EXPECT_NE(l->name.find("memory.max"), std::string::npos) << l->name;
  EXPECT_FALSE(rbc::memory::cgroup_limit("0::/elsewhere\n", (root / "none").string()));
  fs::remove_all(root);
}

// cgroup v1: the memory controller's line, mounted at root/memory; its "unlimited" is a number
// near 2^63 and is no limit.
TEST(AvailableMemory, CgroupV1SkipsTheUnlimitedValue) {
  const fs::path root = scratch("cg1");
  const std::string self = "5:cpu,cpuacct:/x\n4:memory:/process_api/abc\n0::/\n";
  put(root / "memory/process_api/abc/memory.limit_in_bytes", "9223372036854771712\n");
  put(root / "memory/process_api/abc/memory.usage_in_bytes", "234782720\n");
  EXPECT_FALSE(rbc::memory::cgroup_limit(self, root.string()));
  put(root / "memory/process_api/memory.limit_in_bytes", "4294967296\n");
  put(root / "memory/process_api/memory.usage_in_bytes", "1073741824\n");
  put(root / "memory/process_api/memory.stat", "cache 0\ntotal_inactive_file 73741824\n");
  const auto l = rbc::memory::cgroup_limit(self, root.string());
  ASSERT_TRUE(l);
  EXPECT_DOUBLE_EQ(l->available(), 4294967296.0 - (1073741824.0 - 73741824.0));
  fs::remove_all(root);
}

// RBCRHEO_MEMORY_LIMIT_BYTES: a whole number of bytes >= 1, or a refusal naming it.
TEST(AvailableMemory, EnvironmentLimitIsAWholeNumberOfBytes) {
  const char* name = "RBCRHEO_TEST_MEMORY_LIMIT";
  ::unsetenv(name);
  EXPECT_FALSE(rbc::memory::environment_limit(name));
  ::setenv(name, "4000000000", 1);
  ASSERT_TRUE(rbc::memory::environment_limit(name));
  EXPECT_DOUBLE_EQ(rbc::memory::environment_limit(name)->available(), 4e9);
  for (const char* bad : {"4GB", "-1", "0", ""}) {
    ::setenv(name, bad, 1);
    try {
      rbc::memory::environment_limit(name);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const rbc::InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(name), std::string::npos) << m;
      EXPECT_NE(m.find("whole number of bytes >= 1"), std::string::npos) << m;
    }
  }
  ::unsetenv(name);
}

// The limit with the least room decides; above 90% of it warns, above it refuses; an
// address-space limit carries the stacks as well.
TEST(AvailableMemory, JudgeTakesTheTightestLimit) {
  const std::vector<MemoryLimit> limits = {{"ram", 1000, 0, false}, {"address space", 1500, 200, true}};
  auto v = rbc::memory::judge(850, 0, limits);  // room: ram 150, address space 450
  ASSERT_TRUE(v.tightest);
  EXPECT_EQ(v.tightest->name, "ram");
  EXPECT_TRUE(v.fits);
  EXPECT_FALSE(v.close);  // 850 <= 0.9 x 1000
  v = rbc::memory::judge(950, 0, limits);
  EXPECT_TRUE(v.fits);
  EXPECT_TRUE(v.close);
  v = rbc::memory::judge(1001, 0, limits);
  EXPECT_FALSE(v.fits);
  v = rbc::memory::judge(850, 500, limits);  // the stacks make the address space (1300 free) the tighter
  EXPECT_EQ(v.tightest->name, "address space");
  EXPECT_DOUBLE_EQ(v.need, 1350);
  EXPECT_FALSE(v.fits);
  EXPECT_FALSE(rbc::memory::judge(1e30, 0, {}).tightest);  // no limit known: nothing to say
  EXPECT_TRUE(rbc::memory::judge(1e30, 0, {}).fits);
}
