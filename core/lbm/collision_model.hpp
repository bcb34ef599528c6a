#pragma once
// Which collision operator a fluid solver applies (scene keys fluid.collision, fluid.Lambda):
// BGK, the paper's, or TRT with its magic parameter Lambda (core/lbm/trt_collision.hpp).
namespace rbc::lbm {

enum class CollisionModel { bgk, trt };

struct Collision {
  CollisionModel model = CollisionModel::bgk;
  double Lambda = 3.0 / 16.0;  // TRT only: (tau+ - 1/2)(tau- - 1/2)
  bool trt() const { return model == CollisionModel::trt; }
};

}  // namespace rbc::lbm
