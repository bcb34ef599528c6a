#pragma once
// A diverged run (docs/stability.md, "What the solver does when a run diverges"): the first
// sampled quantity that is not finite, and the message that stops the run with exit code 1.
#include <string>

#include "core/run/cell_stages.hpp"

namespace rbc::run {

// The first of wall_stress and the cell observables (c may be nullptr) that is not finite, or nullptr.
const char* first_non_finite(double wall_stress, const CellObservables* c);

// What happened, when, and the usual cause with its remedies; what names a quantity or is a
// marker check's own sentence.
std::string instability_message(const std::string& what, double t, long long step);

}  // namespace rbc::run
