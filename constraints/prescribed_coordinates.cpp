#include "constraints/prescribed_coordinates.h"

#include "core/errors.h"

namespace slidebeam {

PrescribedCoordinates::PrescribedCoordinates(std::string name, std::vector<Item> items)
    : Component(std::move(name)), items_(std::move(items)) {
  require(!items_.empty(), "PrescribedCoordinates: no coordinates");
}

void PrescribedCoordinates::prepare(DofMap& dofs) {
  for (const Item& it : items_) dofs.drive(it.coord, it.f, kind() + " '" + name() + "'");
}

void PrescribedCoordinates::bind(const DofMap& dofs, SparseAssembler&) {
  idx_.clear();
  for (const Item& it : items_) idx_.push_back(dofs.index(it.coord));
}

}  // namespace slidebeam
