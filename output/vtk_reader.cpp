// The one translation unit that includes VTK (keeps build times low).
#include "output/vtk_reader.h"
#include <stdexcept>

#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUtilities.h>

#include <stdexcept>

namespace slidebeam {

std::vector<double> VtuSummary::pointArray(const std::string& name) const {
  for (const auto& [n, v] : pointData)
    if (n == name) return v;
  return {};
}

VtuSummary readVtu(const std::string& path) {
  vtkNew<vtkXMLUnstructuredGridReader> r;
  if (!r->CanReadFile(path.c_str())) throw std::runtime_error("VTK cannot read '" + path + "'");
  r->SetFileName(path.c_str());
  r->Update();
  vtkUnstructuredGrid* g = r->GetOutput();
  VtuSummary s;
  s.points = static_cast<int>(g->GetNumberOfPoints());
  s.cells = static_cast<int>(g->GetNumberOfCells());
  for (int i = 0; i < g->GetPointData()->GetNumberOfArrays(); ++i) {
    vtkDataArray* a = g->GetPointData()->GetArray(i);
    s.pointArrays.push_back(a->GetName());
    std::vector<double> v(a->GetNumberOfTuples());
    for (vtkIdType k = 0; k < a->GetNumberOfTuples(); ++k) v[k] = a->GetComponent(k, 0);
    s.pointData.emplace_back(a->GetName(), std::move(v));
  }
  for (int i = 0; i < g->GetCellData()->GetNumberOfArrays(); ++i)
    s.cellArrays.push_back(g->GetCellData()->GetArrayName(i));
  for (vtkIdType k = 0; k < g->GetNumberOfPoints(); ++k) {
    double p[3];
    g->GetPoint(k, p);
    s.x.push_back(p[0]);
    s.y.push_back(p[1]);
  }
  return s;
}

std::vector<std::string> readPvdFiles(const std::string& path) {
  vtkXMLDataElement* root = vtkXMLUtilities::ReadElementFromFile(path.c_str());
  if (!root) throw std::runtime_error("VTK cannot parse '" + path + "'");
  std::vector<std::string> files;
  vtkXMLDataElement* coll = root->FindNestedElementWithName("Collection");
  if (coll)
    for (int i = 0; i < coll->GetNumberOfNestedElements(); ++i) {
      const char* f = coll->GetNestedElement(i)->GetAttribute("file");
      if (f) files.push_back(f);
    }
  root->Delete();
  return files;
}

}  // namespace slidebeam
