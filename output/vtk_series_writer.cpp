#include "output/vtk_series_writer.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/errors.h"
#include "output/partial_file.h"

namespace slidebeam {
namespace {

// One appended-data block: UInt64 byte count, then the raw little-endian values.
template <class T>
std::uint64_t appendBlock(std::string& data, const std::vector<T>& v) {
  const std::uint64_t offset = data.size(), n = v.size() * sizeof(T);
  data.append(reinterpret_cast<const char*>(&n), sizeof n);
  data.append(reinterpret_cast<const char*>(v.data()), n);
  return offset;
}

void dataArray(std::string& xml, const char* type, const std::string& name, int comps, std::uint64_t offset) {
  char buf[256];
  std::snprintf(
      buf, sizeof buf,
      "        <DataArray type=\"%s\" Name=\"%s\" NumberOfComponents=\"%d\" format=\"appended\" offset=\"%llu\"/>\n",
      type, name.c_str(), comps, static_cast<unsigned long long>(offset));
  xml += buf;
}

// Attribute text for XML: the file names come from the scene's file name.
std::string xmlEscaped(const std::string& s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      case '\'': r += "&apos;"; break;
      default: r += c;
    }
  }
  return r;
}

double wallNow() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

bool allFinite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

bool allFinite(const std::map<std::string, Drawing::Array>& arrays) {
  for (const auto& [name, a] : arrays)
    if (!allFinite(a.data)) return false;
  return true;
}

}  // namespace

VtkSeriesWriter::VtkSeriesWriter(std::string dir, std::string stem) : dir_(std::move(dir)), stem_(std::move(stem)) {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir_, ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() > stem_.size() + 5 && n.compare(0, stem_.size() + 1, stem_ + "_") == 0 &&
        n.compare(n.size() - 4, 4, ".vtu") == 0)
      std::filesystem::remove(e.path(), ec);
  }
}

void VtkSeriesWriter::flush() {
  if (indexed_ != files_.size()) writeIndex();
}

void VtkSeriesWriter::write(double t, const Drawing& d) {
  // The padded arrays are built once per frame, for the check and for the writing.
  const auto pointData = d.pointArrays(), cellData = d.cellArrays();
  if (!allFinite(d.x()) || !allFinite(d.y()) || !allFinite(pointData) || !allFinite(cellData))
    throw NumericalError("the state to draw at t = " + std::to_string(t) + " is not finite; no VTK frame written", t);
  // The frame's text and data in buffers kept from frame to frame: fresh ones (about
  // 110 kB a frame on the spaghetti) cost its output a third more time (performance.md,
  // session 16).
  std::string &xml = xml_, &data = data_;
  xml.clear();
  data.clear();
  char buf[256];
  xml +=
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n  <UnstructuredGrid>\n";
  std::snprintf(buf, sizeof buf, "    <Piece NumberOfPoints=\"%d\" NumberOfCells=\"%d\">\n", d.numPoints(),
                d.numCells());
  xml += buf;
  auto arrays = [&](const char* section, const std::map<std::string, Drawing::Array>& m) {
    xml += std::string("      <") + section + ">\n";
    for (const auto& [name, a] : m) dataArray(xml, "Float64", name, a.components, appendBlock(data, a.data));
    xml += std::string("      </") + section + ">\n";
  };
  arrays("PointData", pointData);
  arrays("CellData", cellData);
  std::vector<double> pts(3 * static_cast<std::size_t>(d.numPoints()));
  for (int i = 0; i < d.numPoints(); ++i) {
    pts[3 * i] = d.x()[i];
    pts[3 * i + 1] = d.y()[i];
    pts[3 * i + 2] = 0.0;
  }
  xml += "      <Points>\n";
  dataArray(xml, "Float64", "Points", 3, appendBlock(data, pts));
  xml += "      </Points>\n      <Cells>\n";
  const std::vector<std::int64_t> conn(d.connectivity().begin(), d.connectivity().end()),
      offs(d.cellOffsets().begin() + 1, d.cellOffsets().end());
  std::vector<std::uint8_t> types;
  for (auto ct : d.cellTypes()) types.push_back(static_cast<std::uint8_t>(ct));
  dataArray(xml, "Int64", "connectivity", 1, appendBlock(data, conn));
  dataArray(xml, "Int64", "offsets", 1, appendBlock(data, offs));
  dataArray(xml, "UInt8", "types", 1, appendBlock(data, types));
  xml += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";
  const std::string tail = "\n  </AppendedData>\n</VTKFile>\n";
  std::snprintf(buf, sizeof buf, "_%05d.vtu", frames());
  const std::string file = stem_ + buf, path = dir_ + "/" + file;
  const PartialFileMark partial(path);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write VTK frame '" + path + "': " + std::strerror(errno));
  const bool ok = std::fwrite(xml.data(), 1, xml.size(), f) == xml.size() &&
                  std::fwrite(data.data(), 1, data.size(), f) == data.size() &&
                  std::fwrite(tail.data(), 1, tail.size(), f) == tail.size();
  if (std::fclose(f) != 0 || !ok) {
    std::remove(path.c_str());  // a torn frame must not lie beside the listed ones
    throw std::runtime_error("cannot write VTK frame '" + path + "' (disk full?)");
  }
  times_.push_back(t);
  files_.push_back(file);
  if (wallNow() - lastIndex_ >= 0.2) writeIndex();
}

void VtkSeriesWriter::writeIndex() {
  const std::string path = pvdPath(), tmp = path + ".tmp";
  const PartialFileMark partial(tmp);
  std::string s =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  char buf[64];
  for (std::size_t i = 0; i < files_.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.12g", times_[i]);
    s += "    <DataSet timestep=\"" + std::string(buf) + "\" group=\"\" part=\"0\" file=\"" + xmlEscaped(files_[i]) +
         "\"/>\n";
  }
  s += "  </Collection>\n</VTKFile>\n";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  const bool ok = f && std::fwrite(s.data(), 1, s.size(), f) == s.size();
  if ((f && std::fclose(f) != 0) || !ok) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write '" + tmp + "' (disk full?); the previous index is kept");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot replace '" + path + "'");
  indexed_ = files_.size();
  lastIndex_ = wallNow();
}

}  // namespace slidebeam
