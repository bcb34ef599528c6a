// Scene validation: every key known, typed and in range; errors name the
// key, the value and the allowed range; units derived as in core/scene/units.hpp.
#include <gtest/gtest.h>

#include <set>
#include <variant>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/cells/cell_placement.hpp"
#include "core/input_error.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/scene_schema.hpp"
#include "core/scene/units.hpp"

using namespace rbc;

namespace {
std::string error_of(const std::string& toml, const std::vector<std::string>& sets = {}) {
  try {
    scene::load_scene_text(toml, "test.toml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST(Scene, DefaultsFillEveryKey) {
  const auto s = scene::load_scene_text("", "empty.toml");
  EXPECT_EQ(s.a0_nodes, 8);
  EXPECT_DOUBLE_EQ(s.Re, 0.2);
  EXPECT_EQ(s.mode, "oscillatory");
  EXPECT_DOUBLE_EQ(s.C, 100.0);
  EXPECT_DOUBLE_EQ(s.kb, 5e-19);
}

// One key table (core/scene/scene_schema.hpp) sets every Scene member: an empty scene parses to
// the struct's own defaults, member by member, and the table binds every key to a distinct member
// (so a key added to the struct but not to the table, or bound twice, is caught here).
TEST(Scene, TheKeyTableBindsEveryMemberOnceWithTheStructsDefaults) {
  const scene::Scene parsed = scene::load_scene_text("", "empty.toml"), built{};
  EXPECT_EQ(parsed.to_toml(), [&] {
    scene::Scene b = built;
    b.name = parsed.name;
    return b.to_toml();
  }());
  const scene::Scene probe{};
  std::set<const void*> members;
  for (const auto& k : scene::schema())
    std::visit([&](auto scene::Scene::*m) { members.insert(&(probe.*m)); }, k.member);
  std::set<std::ptrdiff_t> offsets;
  for (const void* p : members) offsets.insert(static_cast<const char*>(p) - reinterpret_cast<const char*>(&probe));
  EXPECT_EQ(offsets.size(), scene::schema().size()) << "two keys bind the same Scene member";
}

TEST(Scene, UnknownKeySuggestsNearest) {
  const auto e = error_of("[shear]\nf_inn = 0.3\n");
  EXPECT_TRUE(contains(e, "shear.f_inn")) << e;
  EXPECT_TRUE(contains(e, "did you mean shear.f_in")) << e;
  const auto e2 = error_of("[fluid]\nRE = 0.3\n");
  EXPECT_TRUE(contains(e2, "fluid.Re")) << e2;
  const auto e3 = error_of("[shear]\nmode = \"oscillatory\"\n[domain]\nf_in = 0.3\n");
  EXPECT_TRUE(contains(e3, "did you mean shear.f_in")) << e3;  // right key, wrong section
}

TEST(Scene, WrongTypeNamesKeyValueAndRange) {
  const auto e = error_of("[domain]\na0_nodes = 8.5\n");
  EXPECT_TRUE(contains(e, "domain.a0_nodes = 8.5")) << e;
  EXPECT_TRUE(contains(e, "integer in [2, 64]")) << e;
  const auto e2 = error_of("[shear]\nmode = 3\n");
  EXPECT_TRUE(contains(e2, "one of: oscillatory, steady")) << e2;
  const auto e3 = error_of("[fluid]\nRe = \"fast\"\n");
  EXPECT_TRUE(contains(e3, "fluid.Re = \"fast\"")) << e3;
}

TEST(Scene, OutOfRangeNamesKeyValueAndRange) {
  const auto e = error_of("[fluid]\ntau0 = 0.5\n");
  EXPECT_TRUE(contains(e, "fluid.tau0 = 0.5")) << e;
  EXPECT_TRUE(contains(e, "[0.505, 20]")) << e;
  const auto e2 = error_of("[shear]\nf_in = -1.0\n");
  EXPECT_TRUE(contains(e2, "(0, 100]")) << e2;
  const auto e3 = error_of("", {"shear.mode=wobbly"});
  EXPECT_TRUE(contains(e3, "shear.mode = \"wobbly\"")) << e3;
}

TEST(Scene, OverridesApplyAndAreChecked) {
  const auto s = scene::load_scene_text("[shear]\nf_in = 0.1\n", "t.toml", {"shear.f_in=0.5", "shear.mode=steady"});
  EXPECT_DOUBLE_EQ(s.f_in, 0.5);
  EXPECT_EQ(s.mode, "steady");
  EXPECT_TRUE(contains(error_of("", {"shear.fin=0.5"}), "did you mean shear.f_in"));
  EXPECT_TRUE(contains(error_of("", {"f_in=0.5"}), "section.key=value"));
  // The top-level name (docs/scenes.md): a bare word or a quoted string; a number is refused.
  EXPECT_EQ(scene::load_scene_text("", "t.toml", {"name=sweep_f0.5"}).name, "sweep_f0.5");
  EXPECT_EQ(scene::load_scene_text("", "t.toml", {"name=\"my run\""}).name, "my run");
  EXPECT_TRUE(contains(error_of("", {"name=3"}), "name = 3"));
}

TEST(Scene, ResolvedSceneRoundTrips) {
  const auto s = scene::load_scene_text(scene::default_scene_toml(), "d", {"fluid.Re=0.123456789012345"});
  const auto s2 = scene::load_scene_text(s.to_toml(), "resolved");
  EXPECT_EQ(s2.to_toml(), s.to_toml());
  EXPECT_DOUBLE_EQ(s2.Re, 0.123456789012345);
}

TEST(Units, DerivedLatticeQuantities) {
  // Paper II.A: 16 x 10 x 16 a0 at 16 nodes per radius, Re = 0.2.
  const auto s = scene::load_scene_text("[domain]\na0_nodes = 16\n[fluid]\ntau0 = 1.0\n[shear]\nf_in = 0.1\n", "p");
  const auto u = derive_units(s);
  EXPECT_EQ(u.grid.nx, 256);
  EXPECT_EQ(u.grid.ny, 160);
  EXPECT_EQ(u.grid.nz, 256);
  const double nu = 0.5 / 3, gd = 0.2 * nu / 256;  // Re nu / a0^2
  EXPECT_DOUBLE_EQ(u.gamma_dot0, gd);
  EXPECT_DOUBLE_EQ(u.U_wall, gd * 80);
  EXPECT_DOUBLE_EQ(u.Ma_wall, gd * 80 * std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(u.steps_per_period, 1 / (0.1 * gd));
  EXPECT_DOUBLE_EQ(u.tau1, 0.5 + 5 * 0.5);
  EXPECT_NEAR(u.kb_star, 5e-19 / (4e-6 * 16e-12), 1e-18);  // = 0.0078125
}

TEST(Units, RefusesUnstableOrIllPosedCombinations) {
  auto msg = [](const std::string& toml) {
    try {
      derive_units(scene::load_scene_text(toml, "t"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_TRUE(contains(msg("[fluid]\nRe = 90.0\ntau0 = 2.0\n[domain]\na0_nodes = 2\n"), "wall Mach number"));
  EXPECT_TRUE(contains(msg("[domain]\nLx = 1.1\na0_nodes = 4\n"), "domain.Lx = 1.1"));
  EXPECT_TRUE(contains(msg("[shear]\nsamples_per_period = 100000\nf_in = 50.0\n"), "shear.samples_per_period"));
  EXPECT_TRUE(contains(msg("[cells]\nphi = 0.6\n"), "cells.phi"));  // more than fit the box
  EXPECT_TRUE(contains(msg("[cells]\ncount = 1\ny = 4.5\n"), "cells.y = 4.5"));
  // A run that ends before its first row (schema defaults: 100 rows per period of 10 strain) is valid,
  // with a warning that names t_end and the length that gives a row.
  EXPECT_TRUE(msg("[shear]\nt_end = 0.05\n").empty());
  {
    const auto w = derive_units(scene::load_scene_text("[shear]\nt_end = 0.05\n", "t")).warnings;
    ASSERT_EQ(w.size(), 1u);
    EXPECT_TRUE(contains(w[0], "shear.t_end = 0.05")) << w[0];
    EXPECT_TRUE(contains(w[0], "t_end > 0.1")) << w[0];
    EXPECT_TRUE(derive_units(scene::load_scene_text("[shear]\nt_end = 0.11\n", "t")).warnings.empty());
  }
  // More than 10,000 checkpoints (as for VTK snapshots) names the key and the smallest interval.
  EXPECT_TRUE(contains(msg("[shear]\nt_end = 100.0\n[output]\ncheckpoint_interval = 0.001\n"),
                       "checkpoint_interval >= t_end/10000 = 0.01"));
  // A gap too narrow for any y names domain.H and its lower bound, 2 (1 + 2/a0_nodes) = 3 at 4 nodes.
  const std::string narrow = msg("[domain]\nH = 2.0\na0_nodes = 4\n[cells]\ncount = 1\n");
  EXPECT_TRUE(contains(narrow, "domain.H = 2")) << narrow;
  EXPECT_TRUE(contains(narrow, "allowed: domain.H >= 3")) << narrow;
  EXPECT_TRUE(contains(msg("[domain]\nLx = 2.0\na0_nodes = 4\n[cells]\ncount = 1\n"), "domain.Lz >= 3"));
}

// docs/scenes.md must document every key of the schema (generated by `rbcrheo info --keys`).
TEST(Scene, DocsListEveryKey) {
  std::ifstream in(std::string(RBC_SOURCE_DIR) + "/docs/scenes.md");
  ASSERT_TRUE(in) << "docs/scenes.md missing";
  std::stringstream b;
  b << in.rdbuf();
  for (const auto& k : scene::schema()) {
    EXPECT_TRUE(contains(b.str(), "### [" + k.section + "]")) << k.section;
    EXPECT_TRUE(contains(b.str(), "| `" + k.key + "` |")) << k.full();
  }
}

// Every shipped scene parses and derives.
TEST(Scene, ShippedScenesAreValid) {
  for (const char* name : {"saos_cell_free.toml", "couette_steady.toml", "stokes_layer.toml"}) {
    const std::string path = std::string(RBC_SOURCE_DIR) + "/data/scenes/" + name;
    EXPECT_NO_THROW(derive_units(scene::load_scene(path))) << path;
  }
}

// The paper's cases (data/scenes/paper/, docs/paper.md) parse, derive and ask for the paper's
// cell counts: app. A's 258, 344 and 442 (decision 45) and 672 at phi = 0.41.
TEST(Scene, PaperScenesAreValidWithThePaperCounts) {
  const std::pair<const char*, int> cases[] = {
      {"height_H7.5", 258},         {"height_H10", 344},        {"height_H12.5", 442},      {"physiological_f0.5", 672},
      {"physiological_f1", 672},    {"physiological_f2", 672},  {"physiological_f5", 672}};
  for (const auto& [name, N] : cases) {
    const std::string path = std::string(RBC_SOURCE_DIR) + "/data/scenes/paper/" + name + ".toml";
    const scene::Scene s = scene::load_scene(path);
    LatticeUnits u;
    ASSERT_NO_THROW(u = derive_units(s)) << path;
    const auto ref = cells::reference_shape(s);
    EXPECT_EQ(cells::requested_cells(s, u, cells::counting_volume(s, ref)), N) << path;
    EXPECT_EQ(s.pre_shear, 40.0) << path;  // paper II.C: gamma_dot0 t >= 40 before the oscillation
    EXPECT_EQ(s.shape, "rbc") << path;
  }
}

// The membrane stability number (docs/stability.md): S_K = K / nu0 with the small-strain area
// modulus K = Gs (1 + 2C) for Skalak and 3 Gs for neo-Hookean, Sigma = S_K / h (h the mean mesh
// edge in dx), and a warning exactly when Sigma exceeds the largest value measured stable.
TEST(Units, MembraneStabilityNumberAndWarning) {
  auto units = [](const std::string& law, double Ca0) {
    return derive_units(scene::load_scene_text(
        "[domain]\na0_nodes = 8\n[fluid]\nRe = 0.2\ntau0 = 1.0\n[shear]\nmode = \"steady\"\nt_end = 1.0\n"
        "[cells]\ncount = 1\nshape = \"sphere\"\nmesh_level = 4\nkb = 0.0\nlambda = 1.0\nC = 100.0\nlaw = \"" +
            law + "\"\nCa0 = " + std::to_string(Ca0) + "\n",
        "t"));
  };
  auto warned = [](const LatticeUnits& u) {
    for (const auto& w : u.warnings)
      if (w.find("membrane stability number") != std::string::npos) return true;
    return false;
  };
  const LatticeUnits a = units("skalak", 0.03), b = units("skalak", 0.02), c = units("neo-hookean", 0.0005);
  EXPECT_DOUBLE_EQ(a.area_stiffness_per_step, a.Gs * 201 / a.nu0);
  EXPECT_DOUBLE_EQ(c.area_stiffness_per_step, c.Gs * 3 / c.nu0);
  // Level-4 icosphere edges: 0.0755 a0 on average (0.604 dx at a0 = 8), within 1% by geometry
  // (20 * 4^4 flat triangles on the unit sphere: edge ~ sqrt(4 pi / 5120 * 4 / sqrt 3)).
  EXPECT_NEAR(a.mesh_spacing, 8 * std::sqrt(4 * M_PI / 5120 * 4 / std::sqrt(3.0)), 0.01 * a.mesh_spacing);
  EXPECT_DOUBLE_EQ(a.membrane_stability_number, a.area_stiffness_per_step / a.mesh_spacing);
  EXPECT_EQ(warned(a), a.membrane_stability_number > kStableMembraneNumber);
  EXPECT_FALSE(warned(a));  // Sigma = 46.2: the measured stable case
  EXPECT_TRUE(warned(b));   // Sigma = 69.3: the measured unstable case
  EXPECT_FALSE(warned(c));
}

// Sigma nu0 = K dt^2/(rho h dx^2) decides where Sigma alone does not: the capsule of
// docs/stability.md ("Why a stable capsule's D swings": C = 10, Ca0 = 0.01, level 4, a0 = 8)
// ran at tau0 = 1 (Sigma 14.5, Sigma nu0 2.4) and stopped at tau0 = 2 (Sigma 43.5, below
// Sigma's stable 46.3, but Sigma nu0 21.8, above 10.9). The header warns for the second only, and
// info predicts the steady swing from h: 9.3% at the level-4 mesh (0.60 dx), 1.5% at level 3.
TEST(Units, CouplingNumberWarnsWhereSigmaDoesNot) {
  auto units = [](double tau0, int level) {
    return derive_units(scene::load_scene_text(
        "[domain]\na0_nodes = 8\n[fluid]\nRe = 0.2\ntau0 = " + std::to_string(tau0) +
            "\n[shear]\nmode = \"steady\"\nt_end = 1.0\n[cells]\ncount = 1\nshape = \"sphere\"\nmesh_level = " +
            std::to_string(level) + "\nkb = 0.0\nlambda = 1.0\nC = 10.0\nlaw = \"skalak\"\nCa0 = 0.01\n",
        "t"));
  };
  auto warned = [](const LatticeUnits& u) {
    for (const auto& w : u.warnings)
      if (w.find("coupling number") != std::string::npos) return true;
    return false;
  };
  const LatticeUnits one = units(1.0, 4), two = units(2.0, 4), three = units(1.0, 3);
  EXPECT_NEAR(one.membrane_stability_number, 14.5, 0.05);  // the values docs/stability.md reports
  EXPECT_NEAR(two.membrane_stability_number, 43.5, 0.1);
  EXPECT_DOUBLE_EQ(two.coupling_number, two.membrane_stability_number * two.nu0);
  EXPECT_LT(two.membrane_stability_number, kStableMembraneNumber);
  EXPECT_GT(two.coupling_number, kUnstableCouplingNumber);
  EXPECT_FALSE(warned(one));
  EXPECT_TRUE(warned(two));
  EXPECT_NEAR(predicted_steady_swing_percent(one.mesh_spacing), 9.33, 0.01);  // measured h, measured swing
  EXPECT_NEAR(predicted_steady_swing_percent(three.mesh_spacing), 1.48, 0.01);
  EXPECT_DOUBLE_EQ(predicted_steady_swing_percent(0.1), 9.78);  // outside the measured range: nearest
  EXPECT_DOUBLE_EQ(predicted_steady_swing_percent(one.mesh_spacing, "peskin4"), 0.46);  // the key's run, same case
  // The accuracy map's D error (docs/stability.md): the measured a0, 1/a0 beyond, none off the map.
  EXPECT_DOUBLE_EQ(predicted_D_error_percent(6, 1.0, "bgk", "cosine4"), 24.10);
  EXPECT_DOUBLE_EQ(predicted_D_error_percent(16, 1.0, "bgk", "cosine4"), 14.35 * 8 / 16);
  EXPECT_NEAR(predicted_D_error_percent(7, 1.0, "bgk", "cosine4"), 24.10 + (14.35 - 24.10) * (1.0 / 7 - 1.0 / 6) / (1.0 / 8 - 1.0 / 6), 1e-12);
  EXPECT_DOUBLE_EQ(predicted_D_error_percent(6, 1.0, "bgk", "peskin4"), 19.62);
  EXPECT_TRUE(std::isnan(predicted_D_error_percent(8, 2.0, "bgk", "cosine4")));
  EXPECT_TRUE(std::isnan(predicted_D_error_percent(8, 1.0, "trt", "cosine4")));
  EXPECT_TRUE(std::isnan(predicted_D_error_percent(6, 1.0, "bgk", "roma3")));
  EXPECT_TRUE(std::isnan(predicted_steady_swing_percent(0.6, "roma3")));
}

// Roma's 3-point kernel has its own measured limit (data/validation/roma3_stability.csv): the
// nearly rigid capsule at a0 = 6, TRT tau0 = 2 ran at Ca0 = 0.015 and stopped at 0.012 and 0.01,
// where the cosine kernel runs. The header warns at 0.01 for roma3 only, and not at 0.015.
TEST(Units, RomaKernelWarnsAtItsOwnCouplingLimit) {
  auto units = [](double Ca0, const char* kernel) {
    return derive_units(scene::load_scene_text(
        scene::default_scene_toml(), "t",
        {"cells.count=1", "cells.phi=0", "cells.shape=sphere", "cells.law=skalak", "cells.C=1", "cells.kb=0",
         "cells.lambda=1", "cells.Ca0=" + std::to_string(Ca0), "domain.a0_nodes=6", "cells.mesh_level=3",
         "fluid.collision=trt", "fluid.tau0=2", std::string("cells.delta_kernel=") + kernel}));
  };
  auto warned = [](const LatticeUnits& u) {
    for (const auto& w : u.warnings)
      if (w.find("coupling number") != std::string::npos) return true;
    return false;
  };
  const LatticeUnits ran = units(0.015, "roma3"), stopped = units(0.01, "roma3"), cosine = units(0.01, "cosine4");
  EXPECT_LE(ran.coupling_number, kStableCouplingNumberRoma3);
  EXPECT_GT(units(0.012, "roma3").coupling_number, kUnstableCouplingNumberRoma3 - 1e-9);
  EXPECT_FALSE(warned(ran));
  EXPECT_TRUE(warned(stopped));
  EXPECT_FALSE(warned(cosine));
  EXPECT_DOUBLE_EQ(stopped.coupling_number, cosine.coupling_number);  // the number is the scene's; the limit is the kernel's
}

// A viscosity contrast under a large outer Lambda loses its SAOS phase lag (docs/rheology-accuracy.md sec. 1):
// the header warns for the measured bad cases (TRT 4.5, BGK at tau0 = 2: Lambda 2.25) and not for the
// good ones (BGK at tau0 = 1: Lambda 0.25, TRT 3/16) nor without a contrast.
TEST(Units, ViscosityContrastWarnsAtLargeLambda) {
  auto warned = [](const std::string& fluid, double lambda) {
    const LatticeUnits u = derive_units(
        scene::load_scene_text("[domain]\na0_nodes = 4\n[fluid]\nRe = 0.0625\n" + fluid +
                                   "\n[shear]\nmode = \"oscillatory\"\nf_in = 0.16\nt_end = 37.5\n[cells]\ncount = 1\n"
                                   "shape = \"sphere\"\nmesh_level = 2\nkb = 0.0\nlaw = \"neo-hookean\"\nCa0 = 0.05\nlambda = " +
                                   std::to_string(lambda) + "\n",
                               "t"));
    for (const auto& w : u.warnings)
      if (w.find("viscosity contrast") != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(warned("tau0 = 2.0\ncollision = \"trt\"\nLambda = 4.5", 5.0));
  EXPECT_TRUE(warned("tau0 = 1.0\ncollision = \"trt\"\nLambda = 4.5", 5.0));
  EXPECT_TRUE(warned("tau0 = 2.0", 5.0));  // BGK: Lambda = 2.25
  EXPECT_FALSE(warned("tau0 = 1.0", 5.0));  // BGK: Lambda = 0.25, the largest measured good
  EXPECT_FALSE(warned("tau0 = 2.0\ncollision = \"trt\"\nLambda = 0.1875", 5.0));
  EXPECT_FALSE(warned("tau0 = 2.0\ncollision = \"trt\"\nLambda = 4.5", 1.0));  // no contrast: sec. 9's lambda = 1 runs
}

// cells.retraction (decision 55): on a biconcave cell the two faces' coupling points move toward
// each other, and they cross where 2 r_d reaches the centre's thickness, 0.2072 a0
// (core/membrane/evans_fung.hpp): 0.83 dx at a0 = 4, 3.3 dx at a0 = 16. A sphere has no such place.
TEST(Units, RetractionWarnsWhereTheCellsFacesCross) {
  auto warned = [](int a0, const std::string& shape, double r_d) {
    const LatticeUnits u = derive_units(scene::load_scene_text(
        "[domain]\na0_nodes = " + std::to_string(a0) + "\n[cells]\ncount = 1\nshape = \"" + shape +
            "\"\nmesh_level = 2\nretraction = " + std::to_string(r_d) + "\n",
        "t"));
    for (const auto& w : u.warnings)
      if (w.find("cells.retraction") != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(warned(4, "rbc", 0.65));     // 1.3 dx against 0.83
  EXPECT_FALSE(warned(16, "rbc", 0.65));   // against 3.3
  EXPECT_TRUE(warned(8, "rbc_thin", 0.65));  // 1.3 dx against 1.26
  EXPECT_FALSE(warned(4, "sphere", 0.65));
  EXPECT_FALSE(warned(4, "rbc", 0.0));
}

// cells.update_every = k (core/run/cell_update_cycle.hpp): the membrane moves once per k fluid
// steps, so the explicit coupling's numbers are those of a step k dt: Sigma and Sigma nu0 both
// scale by k. The default scene (Sigma 32.7) ran at k = 1 and diverged at k = 2 (Sigma 65.4, at
// step 105) and k = 4 (docs/method/09-multirate.md): the header warns for both. A cell-free
// scene has no cell stage to space out and refuses the key (exit 2).
TEST(Units, UpdateEveryScalesTheMembraneStepsNumbers) {
  auto units = [](int k) {
    return derive_units(scene::load_scene("default", {"cells.update_every=" + std::to_string(k)}));
  };
  auto warned = [](const LatticeUnits& u) {
    for (const auto& w : u.warnings)
      if (w.find("membrane stability number") != std::string::npos &&
          w.find("cells.update_every") != std::string::npos)
        return true;
    return false;
  };
  const LatticeUnits one = units(1), two = units(2), four = units(4);
  EXPECT_NEAR(one.membrane_stability_number, 32.7, 0.05);
  EXPECT_DOUBLE_EQ(two.membrane_stability_number, 2 * one.membrane_stability_number);
  EXPECT_DOUBLE_EQ(four.membrane_stability_number, 4 * one.membrane_stability_number);
  EXPECT_DOUBLE_EQ(four.coupling_number, 4 * one.coupling_number);
  EXPECT_FALSE(warned(one));
  EXPECT_TRUE(warned(two));
  EXPECT_TRUE(warned(four));
  try {
    derive_units(scene::load_scene("default", {"cells.count=0", "cells.update_every=2"}));
    ADD_FAILURE() << "a cell-free scene took cells.update_every = 2";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cells.update_every = 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("allowed: 1"), std::string::npos) << e.what();
  }
}
