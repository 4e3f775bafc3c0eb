#include "io/vtk_series_writer.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSOADataArrayTemplate.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "io/atomic_file.hpp"
#include "io/snapshot_fields.hpp"
#include "sph/eval_context.hpp"

namespace bsph {

template <int D>
VtkSeriesWriter<D>::VtkSeriesWriter(std::filesystem::path dir, std::vector<std::string> fields,
                                    std::map<std::string, double> constants, SnapshotLabel label)
    : dir_(std::move(dir)), fields_(std::move(fields)), constants_(std::move(constants)), label_(std::move(label)) {}

template <int D>
void VtkSeriesWriter<D>::on_snapshot(const Particles<D>& P, const StepInfo& info) {
  const std::string name = fmt::format("particles_{:05d}.vtp", entries_.size());
  // The open faces' buffer particles of the last evaluation follow the reals in P.
  const std::size_t buffers = info.eval ? std::min(info.eval->buffers, P.size() - P.n_real) : 0;
  write_vtp(P, info, dir_ / name, nullptr, buffers);
  entries_.push_back({info.time, name});
  write_pvd();
}

template <int D>
void VtkSeriesWriter<D>::summarize(nlohmann::json& summary, std::vector<std::string>&) const {
  summary["snapshots"] = entries_.size();
}

namespace {

// One store field as a point-data array, by its storage: doubles, material indices and ids
// as arrays of their own type, vectors with three components (unused ones 0, as ParaView
// wants them).
template <class T>
void add_values(vtkPointData* pd, const char* name, vtkIdType n, const std::vector<T>& src) {
  using Array = std::conditional_t<std::is_same_v<T, double>, vtkDoubleArray,
                                   std::conditional_t<std::is_same_v<T, std::int32_t>, vtkIntArray, vtkTypeInt64Array>>;
  vtkNew<Array> a;
  a->SetName(name);
  if constexpr (std::is_same_v<T, double>) {
    // The store's own memory, not a copy (VTK keeps it and only reads it while the writer
    // runs, inside write_vtp): a snapshot's peak memory holds no second copy of each field.
    a->SetArray(const_cast<double*>(src.data()), n, /*save: VTK does not free it*/ 1);
  } else {
    a->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i) a->SetValue(i, src[static_cast<std::size_t>(i)]);
  }
  pd->AddArray(a);
}
// A vector field as three components over the store's own component arrays (no interleaved
// copy); components beyond D read `zeros`.
template <std::size_t D>
vtkSmartPointer<vtkDataArray> soa_vectors(vtkIdType n, const std::array<std::vector<double>, D>& src,
                                          std::vector<double>& zeros) {
  auto a = vtkSmartPointer<vtkSOADataArrayTemplate<double>>::New();
  a->SetNumberOfComponents(3);
  for (int c = 0; c < 3; ++c) {
    double* comp = c < static_cast<int>(D) ? const_cast<double*>(src[static_cast<std::size_t>(c)].data()) : zeros.data();
    a->SetArray(c, comp, n, /*updateMaxId*/ true, /*save: VTK does not free it*/ true);
  }
  return a;
}
template <std::size_t D>
void add_values(vtkPointData* pd, const char* name, vtkIdType n, const std::array<std::vector<double>, D>& src,
                std::vector<double>& zeros) {
  auto a = soa_vectors(n, src, zeros);
  a->SetName(name);
  pd->AddArray(a);
}
void add_uniform(vtkPointData* pd, const char* name, vtkIdType n, double value) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(n);
  a->Fill(value);
  pd->AddArray(a);
}

void add_string(vtkFieldData* fd, const char* name, const std::vector<std::string>& values) {
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  for (const auto& v : values) a->InsertNextValue(v);
  fd->AddArray(a);
}

void add_number(vtkFieldData* fd, const char* name, double value) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, value);
  fd->AddArray(a);
}

// ParaView's Information panel lists these under "Data Arrays"; Python reads them as
// GetFieldData().GetAbstractArray(name).
void add_label(vtkFieldData* fd, const SnapshotLabel& label, const StepInfo& info) {
  add_string(fd, "scene", {label.scene});
  add_string(fd, "material_names", label.materials);  // entry k names material id k
  add_number(fd, "spacing", label.spacing);
  add_number(fd, "step", static_cast<double>(info.step));
  add_number(fd, "dt", info.dt);
  add_string(fd, "blastsph", {label.version});
}

}  // namespace

template <int D>
void VtkSeriesWriter<D>::write_vtp(const Particles<D>& P, const StepInfo& info, const std::filesystem::path& file,
                                   const std::vector<std::uint8_t>* flags, std::size_t buffers) const {
  const double time = info.time;
  const auto n_real = static_cast<vtkIdType>(P.n_real);
  const auto n = static_cast<vtkIdType>(P.n_real + buffers);
  // Points and vector fields read the store's component arrays in place (the unused ones a
  // shared zero array): a snapshot's peak memory holds no interleaved copies of them.
  std::vector<double> zeros(D < 3 ? static_cast<std::size_t>(n) : 0, 0.0);
  vtkNew<vtkPoints> pts;
  pts->SetData(soa_vectors(n, P.x, zeros));
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  // One vertex cell per particle, so the particles render in every representation.
  vtkNew<vtkCellArray> verts;
  if (n < std::numeric_limits<std::int32_t>::max()) verts->Use32BitStorage();
  verts->AllocateExact(n, n);
  for (vtkIdType i = 0; i < n; ++i) verts->InsertNextCell(1, &i);
  poly->SetVerts(verts);

  vtkPointData* pd = poly->GetPointData();
  vtkNew<vtkStringArray> units;
  units->SetName("units");
  for (const std::string& f : fields_) {
    const SnapshotField* info = nullptr;
    for (const auto& sf : snapshot_fields())
      if (sf.name == f) info = &sf;
    if (!info) throw std::logic_error("not a snapshot field: " + f);
    // The store field it is, or is derived from (sph/particle_fields.hpp).
    const std::string& stored = info->derived_from.empty() ? f : info->derived_from;
    bool written = false;
    P.for_each_allocated([&](const FieldInfo& field, const auto& values) {
      if (field.name != stored) return;
      written = true;
      if constexpr (std::is_same_v<std::decay_t<decltype(values)>, std::vector<double>>) {
        if (!info->derived_from.empty()) {
          std::vector<double> inverse(static_cast<std::size_t>(n));
          for (vtkIdType i = 0; i < n; ++i) inverse[i] = 1.0 / values[i];
          add_values(pd, f.c_str(), n, inverse);
          return;
        }
      }
      if constexpr (requires { values[0].data(); })
        add_values(pd, f.c_str(), n, values, zeros);
      else
        add_values(pd, f.c_str(), n, values);
    });
    // An optional field the scene holds constant instead (alpha, kappa without a switch).
    if (!written) {
      const auto it = constants_.find(f);
      add_uniform(pd, f.c_str(), n, it == constants_.end() ? 0.0 : it->second);
    }
    units->InsertNextValue(f + " [" + info->unit + "]");
  }
  {  // which particles are the fluid and which an open face's buffer, for ParaView's filters
    vtkNew<vtkUnsignedCharArray> a;
    a->SetName("kind");
    a->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i) a->SetValue(i, i < n_real ? 0 : 2);
    pd->AddArray(a);
    units->InsertNextValue("kind [0 fluid, 1 wall, 2 buffer]");
  }
  if (flags) {
    vtkNew<vtkUnsignedCharArray> a;
    a->SetName("fault");
    a->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i) a->SetValue(i, i < n_real ? (*flags)[static_cast<std::size_t>(i)] : 0);
    pd->AddArray(a);
  }
  // ParaView takes the time of a lone .vtp from a field array named TimeValue.
  vtkNew<vtkDoubleArray> tv;
  tv->SetName("TimeValue");
  tv->SetNumberOfTuples(1);
  tv->SetValue(0, time);
  poly->GetFieldData()->AddArray(tv);
  poly->GetFieldData()->AddArray(units);
  add_label(poly->GetFieldData(), label_, info);

  // Into memory, then to disk by write_file_atomic: VTK's own file path crashes (a double
  // free in vtkXMLUnstructuredDataWriter) or leaves a truncated file behind when the disk
  // fills, and reports neither; ours names the file and the system's reason.
  vtkNew<vtkXMLPolyDataWriter> w;
  w->WriteToOutputStringOn();
  w->SetInputData(poly);
  w->SetDataModeToBinary();
  w->SetCompressorTypeToZLib();
  if (w->Write() != 1 || w->GetErrorCode() != 0) throw std::runtime_error("VTK could not encode " + file.string());
  write_file_atomic(file, w->GetOutputString());
}

template <int D>
void VtkSeriesWriter<D>::write_pvd() const {
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const Entry& e : entries_)
    s << fmt::format("    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", e.time, e.file);
  s << "  </Collection>\n</VTKFile>\n";
  write_file_atomic(dir_ / "particles.pvd", s.str());
}

template class VtkSeriesWriter<1>;
template class VtkSeriesWriter<2>;

}  // namespace bsph
