#include "core/dof_map.h"

#include "core/coordinate_owner.h"
#include "core/errors.h"

namespace slidebeam {

CoordId DofMap::addCoordinates(int n, const CoordinateOwner* owner) {
  require(!finalized_, "DofMap::addCoordinates after finalize()");
  const CoordId first = nCoords();
  int& local = ownedCount_[owner];
  for (int i = 0; i < n; ++i) coords_.push_back({owner, local++, nullptr, "", {}, -1});
  return first;
}

MultId DofMap::addMultipliers(int n, const CoordinateOwner* owner) {
  require(!finalized_, "DofMap::addMultipliers after finalize()");
  const MultId first = static_cast<MultId>(mults_.size());
  for (int i = 0; i < n; ++i) mults_.push_back({owner, i, -1});
  return first;
}

void DofMap::drive(CoordId c, TimeFunctionPtr f, const std::string& by, LoadControl control) {
  require(!finalized_, "DofMap::drive after finalize()");
  require(f != nullptr, "DofMap::drive: null function");
  Coord& co = coords_.at(c);
  if (co.driver)
    throw InputError(by + ": coordinate " + co.owner->coordinateLabel(co.local) + " is already prescribed by " +
                     co.drivenBy);
  co.driver = std::move(f);
  co.drivenBy = by;
  co.control = control;
}

void DofMap::finalize() {
  require(!finalized_, "DofMap::finalize called twice");
  number();
  finalized_ = true;
}

void DofMap::renumber() {
  require(finalized_, "DofMap::renumber before finalize()");
  number();
}

void DofMap::number() {
  nFree_ = 0;
  nDriven_ = 0;
  nActiveMult_ = 0;
  for (const Coord& c : coords_) (c.driver ? nDriven_ : nFree_)++;
  for (const Mult& m : mults_) nActiveMult_ += m.active ? 1 : 0;
  int nextFree = 0, nextMult = nFree_, nextDriven = nFree_ + nMult();
  owner_of_index_.assign(size(), 0);
  drivenList_.clear();
  for (CoordId id = 0; id < nCoords(); ++id) {
    Coord& c = coords_[id];
    c.index = c.driver ? nextDriven++ : nextFree++;
    owner_of_index_[c.index] = id;
    if (c.driver) drivenList_.push_back({c.index, c.driver.get(), c.control});
  }
  for (MultId m = 0; m < static_cast<MultId>(mults_.size()); ++m) {
    mults_[m].index = mults_[m].active ? nextMult++ : -1;
    if (mults_[m].active) owner_of_index_[mults_[m].index] = -m - 1;
  }
}

std::vector<int> DofMap::coordinateIndices() const {
  std::vector<int> ix;
  for (const Coord& c : coords_) ix.push_back(c.index);
  return ix;
}

std::vector<int> DofMap::multiplierIndices() const {
  std::vector<int> ix;
  for (const Mult& m : mults_) ix.push_back(m.index);
  return ix;
}

std::vector<int> DofMap::rateFromConstraints() const {
  std::vector<int> r;
  for (const Coord& c : coords_)
    if (c.rateFromConstraints && !c.driver) r.push_back(c.index);
  return r;
}

std::string DofMap::label(int i) const {
  if (!finalized_ || i < 0 || i >= size()) return "index " + std::to_string(i);
  const int o = owner_of_index_[i];
  if (o >= 0) {
    const Coord& c = coords_[o];
    return c.owner ? c.owner->coordinateLabel(c.local) : "coordinate " + std::to_string(o);
  }
  const Mult& m = mults_[-o - 1];
  return m.owner ? m.owner->multiplierLabel(m.local) : "multiplier " + std::to_string(-o - 1);
}

}  // namespace slidebeam
