// The fast CPU gather (cpu/gather_spreading.hpp) against the reference scatter
// (reference/ibm_spreading.hpp): fixed-point sums, so the same field bit for bit, the same touched
// nodes and the same scale, for markers in the bulk, near and on both walls, across the periodic
// seams, under both wall rules and both delta kernels, through calls that clear only the previously touched nodes, on 1
// and 2 OpenMP threads, and with a non-finite force.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <vector>

#include "cpu/gather_spreading.hpp"
#include "reference/ibm_spreading.hpp"
#include "verification/ibm/ibm_test_util.hpp"

using namespace rbc;

TEST(FastCpu, GatherSpreadingEqualsReferenceScatterBitForBit) {
  const Grid g{13, 10, 11};
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    for (ibm::WallSpreading rule : {ibm::WallSpreading::adjoint, ibm::WallSpreading::mirror})
    for (ibm::DeltaKernel kernel : {ibm::DeltaKernel::cosine4, ibm::DeltaKernel::peskin4}) {
      reference::ForceSpreader ref(g, rule, kernel);
      cpu::GatherSpreader fast(g, rule, kernel);
      std::vector<double> a(3 * g.nodes(), 0.0), b(3 * g.nodes(), 0.0);
      for (unsigned call = 0; call < 4; ++call) {  // moving markers, Clear::touched after the first
        const auto X = test::random_markers(700, {-20, -1, -20}, {33, 11, 31}, 40 + call);
        const auto F = test::random_markers(700, {-1, -1, -1}, {1, 1, 1}, 50 + call);
        ref.spread(X, F, a, reference::Spreading::Clear::touched);
        fast.spread(X, F, b, reference::Spreading::Clear::touched);
        ASSERT_EQ(a, b) << "threads " << threads << " call " << call;
        ASSERT_EQ(ref.touched_nodes(), fast.touched_nodes());
        ASSERT_EQ(ref.last_scale().e, fast.last_scale().e);
      }
    }
  }
  omp_set_num_threads(omp_get_num_procs());
}

TEST(FastCpu, GatherSpreadingNonFiniteForceAsTheReference) {
  const Grid g{9, 8, 9};
  const std::vector<Vec3> X = {{2.2, 3.1, 2.7}, {6.6, 4.4, 6.1}};
  const std::vector<Vec3> F = {{1, 0, 0}, {0, std::nan(""), 0}};
  std::vector<double> a, b(3 * g.nodes(), 0.0);
  reference::spread_forces(g, X, F, a);
  cpu::GatherSpreader(g).spread(X, F, b, reference::Spreading::Clear::all);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(std::isnan(a[i]), std::isnan(b[i])) << i;
    if (!std::isnan(a[i])) ASSERT_EQ(a[i], b[i]) << i;
  }
}
