// The analyses a scene can run: statics and dynamics (core/scene/scene.h: Analysis).
#pragma once
#include "core/scene/loader.h"
#include "solvers/static_solver.h"
#include "solvers/time_integrator.h"

namespace slidebeam {

class StaticAnalysis final : public Analysis {
 public:
  explicit StaticAnalysis(StaticOptions opt) : opt_(opt) {}
  std::string kind() const override { return "static"; }
  bool run(Scene& scene, State& s, Output& out, RunControl& rc) override;
  double endTime(double tStart) const override { return tStart; }

 private:
  StaticOptions opt_;
};

class DynamicAnalysis final : public Analysis {
 public:
  DynamicAnalysis(IntegratorOptions opt, double tEnd) : opt_(opt), tEnd_(tEnd) {}
  std::string kind() const override { return "dynamic"; }
  bool run(Scene& scene, State& s, Output& out, RunControl& rc) override;
  double endTime(double) const override { return tEnd_; }
  const IntegratorOptions& options() const { return opt_; }

 private:
  IntegratorOptions opt_;
  double tEnd_;
};

void registerSolverTags(TagRegistry& r);

}  // namespace slidebeam
