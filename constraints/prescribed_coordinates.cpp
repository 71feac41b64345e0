#include "constraints/prescribed_coordinates.h"

#include "core/errors.h"

namespace slidebeam {

PrescribedCoordinates::PrescribedCoordinates(std::string name, std::vector<Item> items)
    : Component(std::move(name)), items_(std::move(items)) {
  require(!items_.empty(), "PrescribedCoordinates: no coordinates");
}

void PrescribedCoordinates::prepare(DofMap& dofs) {
  for (const Item& it : items_) dofs.drive(it.coord, it.f, typeName() + " '" + name() + "'", it.control);
}

void PrescribedCoordinates::bind(const DofMap& dofs, SparseAssembler&) {
  idx_.clear();
  for (const Item& it : items_) idx_.push_back(dofs.index(it.coord));
}

std::vector<std::string> PrescribedCoordinates::reactionFields() const { return {"reaction", "lambda"}; }

std::vector<ReactionColumn> PrescribedCoordinates::reactionColumns(const std::vector<std::string>& fields) const {
  std::vector<ReactionColumn> cols;
  const int n = static_cast<int>(items_.size());
  for (int i = 0; i < n; ++i) cols.push_back({items_[i].component, i});
  for (const auto& f : fields)
    if (f == "lambda") {
      for (int i = 0; i < n; ++i) cols.push_back({"lambda_" + items_[i].component, n + i});
      break;
    }
  return cols;
}

double PrescribedCoordinates::reaction(int id, const Eval&, const double* residual) const {
  const int n = static_cast<int>(items_.size());
  return id < n ? residual[idx_[id]] : -residual[idx_[id - n]];
}

}  // namespace slidebeam
