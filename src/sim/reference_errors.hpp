#pragma once
// The run's errors against the exact solution its scene names ([reference], sim/reference.hpp),
// at the end of a completed run: summary.json "errors", reference.csv (the exact profile) and
// the L1 norms in the console report.
#include <optional>

#include "diagnostics/run_observer.hpp"
#include "sim/reference.hpp"
#include "sim/scene.hpp"

namespace bsph {

template <int D>
class ReferenceErrors final : public RunObserver<D> {
 public:
  explicit ReferenceErrors(const Scene& scene) : scene_(scene) {}

  void on_finish(const Particles<D>& P, const StepInfo& info) override {
    time_ = info.time;
    result_ = evaluate_reference(scene_.reference, P, info.time, scene_.spacing, &scene_);
  }
  void summarize(nlohmann::json& summary, std::vector<std::string>& report) const override;
  std::vector<OutputFile> files() const override;

 private:
  const Scene& scene_;
  double time_ = 0.0;
  std::optional<ReferenceResult> result_;
};

extern template class ReferenceErrors<1>;
extern template class ReferenceErrors<2>;

}  // namespace bsph
