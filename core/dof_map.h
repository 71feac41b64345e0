// Numbering of the generalized coordinates Q and the Lagrange multipliers λ.
//
// Objects create coordinates while a model is built and receive stable ids. A
// coordinate is either free (an unknown) or driven (eliminated: its value, rate and
// acceleration come from a TimeFunction; docs/theory.md §T-7.1: a boundary that is
// prescribed is not an unknown). After finalize() every coordinate and multiplier has
// a *unified index* into the state vectors, laid out as
//
//     [ free Q (nFree) | λ (nMult) | driven Q (nDriven) ]
//
// so the Newton unknowns are the leading nFree + nMult entries, and the rows of the
// driven coordinates hold their generalized reaction forces.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/time_function.h"

namespace slidebeam {

class CoordinateOwner;
using CoordId = int;
using MultId = int;

/// How a driven coordinate responds to the static load factor λ (docs/theory.md
/// §T-13.1): not at all, or, when `controlled`, as base + λ (f(t) − base), so that
/// statics can be driven by a displacement as well as by a force.
struct LoadControl {
  bool controlled = false;
  double base = 0;  ///< its value at λ = 0 [m, rad]
};

class DofMap {
 public:
  /// Adds `n` coordinates owned by `owner`; returns the id of the first (ids are
  /// consecutive). The owner's local numbering (for coordinateLabel) continues across calls.
  CoordId addCoordinates(int n, const CoordinateOwner* owner);
  /// Adds `n` multipliers owned by `owner`; returns the id of the first.
  MultId addMultipliers(int n, const CoordinateOwner* owner);
  /// Eliminates coordinate `c`: it follows `f`. Throws InputError when `c` is already
  /// driven (two prescriptions of one coordinate). `by` names the prescribing object.
  void drive(CoordId c, TimeFunctionPtr f, const std::string& by, LoadControl control = {});
  bool isDriven(CoordId c) const { return coords_.at(c).driver != nullptr; }
  /// Marks a free coordinate whose initial rate is not given but follows from the
  /// velocity constraints (e.g. a free domain boundary X_k).
  void setRateFromConstraints(CoordId c) { coords_.at(c).rateFromConstraints = true; }
  /// Unified indices of the coordinates so marked (after finalize).
  std::vector<int> rateFromConstraints() const;

  /// Assigns unified indices. Free coordinates keep their creation order.
  void finalize();
  bool finalized() const { return finalized_; }
  /// Switches multiplier m off (no unified index, no row) or on again. A component whose
  /// constraint count changes with its discretization (a guide over a domain that grows
  /// and shrinks, docs/theory.md §T-14.4) creates the most it can need once and switches
  /// them; the change takes effect at renumber().
  void setMultiplierActive(MultId m, bool active) { mults_.at(m).active = active; }
  bool multiplierActive(MultId m) const { return mults_.at(m).active; }
  /// Assigns unified indices again after multipliers were switched (a topology event);
  /// coordinates keep their ids, their indices may move.
  void renumber();
  /// Unified index of every coordinate id (-1 before finalize), for transferring a state
  /// across renumber().
  std::vector<int> coordinateIndices() const;
  /// Unified index of every multiplier id (-1 when inactive).
  std::vector<int> multiplierIndices() const;

  int nFree() const { return nFree_; }
  /// Number of active multipliers (rows of constraint equations).
  int nMult() const { return nActiveMult_; }
  int nDriven() const { return nDriven_; }
  int nCoords() const { return static_cast<int>(coords_.size()); }
  /// Size of the Newton system, nFree + nMult.
  int nUnknowns() const { return nFree_ + nMult(); }
  /// Length of the unified state vectors.
  int size() const { return nCoords() + nMult(); }

  int index(CoordId c) const { return coords_.at(c).index; }
  /// Unified index of multiplier m; -1 when it is switched off.
  int multIndex(MultId m) const { return mults_.at(m).index; }
  bool isMultiplierIndex(int i) const { return i >= nFree_ && i < nFree_ + nMult(); }

  /// Driven coordinates: unified index and function, for the solvers to update.
  struct Driven {
    int index;
    const TimeFunction* f;
    LoadControl control;
  };
  const std::vector<Driven>& driven() const { return drivenList_; }

  /// Human-readable name of the quantity at unified index `i` ("beam 'b' node 3 u2").
  std::string label(int i) const;

 private:
  struct Coord {
    const CoordinateOwner* owner;
    int local;
    TimeFunctionPtr driver;
    std::string drivenBy;
    LoadControl control;
    int index = -1;
    bool rateFromConstraints = false;
  };
  struct Mult {
    const CoordinateOwner* owner;
    int local;
    int index = -1;
    bool active = true;
  };
  void number();
  std::vector<Coord> coords_;
  std::vector<Mult> mults_;
  std::vector<Driven> drivenList_;
  std::vector<int> owner_of_index_;
  std::map<const CoordinateOwner*, int>
      ownedCount_;  // local numbering continues across calls  // unified index -> coord id (>=0) or -(mult id)-1
  int nFree_ = 0, nDriven_ = 0, nActiveMult_ = 0;
  bool finalized_ = false;
};

}  // namespace slidebeam
