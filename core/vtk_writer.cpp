// The one translation unit that includes VTK (keeps build times low).
#include "core/vtk_writer.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkXMLUtilities.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace slidebeam {

VtkSeriesWriter::VtkSeriesWriter(std::string dir, std::string stem) : dir_(std::move(dir)), stem_(std::move(stem)) {}

void VtkSeriesWriter::write(double t, const Drawing& d) {
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(d.numPoints());
  for (int i = 0; i < d.numPoints(); ++i) pts->SetPoint(i, d.x()[i], d.y()[i], 0.0);
  grid->SetPoints(pts);
  grid->Allocate(d.numCells());
  for (int c = 0; c < d.numCells(); ++c) {
    std::vector<vtkIdType> ids(d.cells()[c].begin(), d.cells()[c].end());
    grid->InsertNextCell(static_cast<int>(d.cellTypes()[c]), static_cast<vtkIdType>(ids.size()), ids.data());
  }
  auto addArrays = [](vtkDataSetAttributes* target, const std::map<std::string, Drawing::Array>& arrays) {
    for (const auto& [name, a] : arrays) {
      vtkNew<vtkDoubleArray> arr;
      arr->SetName(name.c_str());
      arr->SetNumberOfComponents(a.components);
      arr->SetNumberOfTuples(static_cast<vtkIdType>(a.data.size() / a.components));
      for (std::size_t k = 0; k < a.data.size(); ++k) arr->SetValue(static_cast<vtkIdType>(k), a.data[k]);
      target->AddArray(arr);
    }
  };
  addArrays(grid->GetPointData(), d.pointArrays());
  addArrays(grid->GetCellData(), d.cellArrays());
  char name[64];
  std::snprintf(name, sizeof name, "_%05d.vtu", frames());
  const std::string file = stem_ + name;
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetFileName((dir_ + "/" + file).c_str());
  w->SetInputData(grid);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  if (w->Write() != 1) throw std::runtime_error("cannot write VTK frame '" + dir_ + "/" + file + "'");
  times_.push_back(t);
  files_.push_back(file);
  writeIndex();
}

void VtkSeriesWriter::writeIndex() const {
  const std::string path = pvdPath(), tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <Collection>\n";
    char buf[64];
    for (std::size_t i = 0; i < files_.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%.12g", times_[i]);
      f << "    <DataSet timestep=\"" << buf << "\" group=\"\" part=\"0\" file=\"" << files_[i] << "\"/>\n";
    }
    f << "  </Collection>\n</VTKFile>\n";
    if (!f) throw std::runtime_error("cannot write '" + tmp + "'");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot replace '" + path + "'");
}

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
  for (int i = 0; i < g->GetCellData()->GetNumberOfArrays(); ++i) s.cellArrays.push_back(g->GetCellData()->GetArrayName(i));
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
