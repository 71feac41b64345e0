// Sensors: named quantities written to sensors.csv as columns `<sensor>.<component>`.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/state.h"

namespace slidebeam {

class System;
class EnergyAccount;

/// What a sensor may read: the system, the state, the full residual at the state (its
/// driven rows are reaction forces; computed only if some sensor needs it) and the
/// energy account (only if some sensor needs it).
struct SensorContext {
  const System& sys;
  const State& state;
  const Eigen::VectorXd* residual = nullptr;
  const EnergyAccount* energy = nullptr;
};

class Sensor {
 public:
  explicit Sensor(std::string name) : name_(std::move(name)) {}
  virtual ~Sensor() = default;
  const std::string& name() const { return name_; }
  /// Component names in output order ("u1", "u2", ...).
  virtual std::vector<std::string> components() const = 0;
  /// Appends one value per component; NaN means "not available at this state" (it is
  /// written as an empty cell, never as a number).
  virtual void evaluate(const SensorContext& c, std::vector<double>& out) const = 0;
  virtual bool needsResidual() const { return false; }
  virtual bool needsEnergy() const { return false; }
  /// Whether its values are constraint forces (multipliers, or driven rows' residuals),
  /// which a time scheme's parasitic modes enter: the output then reports them filtered
  /// in time (output/reaction_filter.h, docs/theory.md (T-33a)).
  virtual bool reportsConstraintForces() const { return false; }

 private:
  std::string name_;
};

}  // namespace slidebeam
