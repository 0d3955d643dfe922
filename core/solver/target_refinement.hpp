#pragma once
// A finer grid next to the target, marched in lockstep with the main one.
//
// Next to the disc, where the current is as strong as the vehicle, V(t, .) has a cliff a few
// tens of metres wide: one node is swept into the disc in minutes, its neighbour 100 m away
// must wait for the tide (core/solver/target_approach.hpp). Every foot point near it blends the
// two sides, and the flown approaches bound V from above only where one steering law finds the
// way. A grid twice as fine there halves the blend: on the Sado job the worst samples next to
// the target came from +8.5 % and +2.5 % above the references at 100 m to within a per cent at
// 50 m (docs/solver.md), but the whole job at 50 m costs four times as much.
//
// So a box round the disc is marched again on a grid `factor` times as fine (the flow refined,
// core/flow/flow_refinement.hpp: the same field), at the same internal times, and after every
// step the two exchange values: the main grid's nodes inside the box's core take the fine
// march's V, and the fine nodes of the box's rim take the main grid's, interpolated as a foot
// point's would be. The rim is wider than a step can carry the vehicle, so no foot point of
// the core leaves the box; the main grid then carries the fine values to the rest of the
// estuary. Only where the flown approaches run (a current near the disc of 0.8 r or more):
// elsewhere the march is accurate next to the disc already (exact cases 1-4).
#include <memory>
#include <vector>

#include "core/flow/flow_field.hpp"
#include "core/solver/layer_march.hpp"

namespace tideplan {

class TargetRefinement {
 public:
  // Null where the plan asks for none (settings.target_refinement <= 1) or the current near
  // the disc stays weak; `flow` and `plan` must outlive it.
  static std::unique_ptr<TargetRefinement> make(const FlowField& flow, const MarchPlan& plan);
  TargetRefinement(const FlowField& flow, const MarchPlan& plan, int i0, int j0, int i1, int j1, int factor);

  // The fine march's step k (LayerMarch::step), then the exchange with `main` after its step k
  // and before either finishes it.
  void step(int k, LayerMarch& main);
  void finish(int k) { fine_->finish(k); }
  const PlaneGrid& fine_grid() const { return flow_.grid; }

 private:
  FlowField flow_;  // the box, refined
  MarchPlan plan_;
  std::unique_ptr<LayerMarch> fine_;
  struct Pair {
    std::size_t main, fine;
  };
  std::vector<Pair> core_;        // main grid node -> the fine node at the same place
  std::vector<std::size_t> rim_;  // fine nodes that take the main grid's values
};

}  // namespace tideplan
