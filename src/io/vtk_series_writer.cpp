#include "io/vtk_series_writer.hpp"

#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/snapshot_fields.hpp"

namespace bsph {

template <int D>
VtkSeriesWriter<D>::VtkSeriesWriter(std::filesystem::path dir, std::vector<std::string> fields,
                                    std::map<std::string, double> constants)
    : dir_(std::move(dir)), fields_(std::move(fields)), constants_(std::move(constants)) {}

template <int D>
void VtkSeriesWriter<D>::on_snapshot(const Particles<D>& P, const StepInfo& info) {
  const std::string name = fmt::format("particles_{:05d}.vtp", entries_.size());
  // The open faces' buffer particles of the last evaluation follow the reals in P.
  const std::size_t buffers = info.eval ? std::min(info.eval->buffers, P.size() - P.n_real) : 0;
  write_vtp(P, info.time, dir_ / name, nullptr, buffers);
  entries_.push_back({info.time, name});
  write_pvd();
}

namespace {

vtkNew<vtkDoubleArray> scalar(const char* name, vtkIdType n, const std::vector<double>& src) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i) a->SetValue(i, src[static_cast<std::size_t>(i)]);
  return a;
}

}  // namespace

template <int D>
void VtkSeriesWriter<D>::write_vtp(const Particles<D>& P, double time, const std::filesystem::path& file,
                                   const std::vector<std::uint8_t>* flags, std::size_t buffers) const {
  const auto n_real = static_cast<vtkIdType>(P.n_real);
  const auto n = static_cast<vtkIdType>(P.n_real + buffers);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i) {
    double x[3] = {0.0, 0.0, 0.0};
    for (int d = 0; d < D; ++d) x[d] = P.x[d][i];
    pts->SetPoint(i, x);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  // One vertex cell per particle, so the particles render in every representation.
  vtkNew<vtkCellArray> verts;
  verts->AllocateExact(n, n);
  for (vtkIdType i = 0; i < n; ++i) verts->InsertNextCell(1, &i);
  poly->SetVerts(verts);

  vtkPointData* pd = poly->GetPointData();
  vtkNew<vtkStringArray> units;
  units->SetName("units");
  for (const std::string& f : fields_) {
    if (f == "velocity") {
      vtkNew<vtkDoubleArray> a;
      a->SetName("velocity");
      a->SetNumberOfComponents(3);
      a->SetNumberOfTuples(n);
      for (vtkIdType i = 0; i < n; ++i) {
        double v[3] = {0.0, 0.0, 0.0};
        for (int d = 0; d < D; ++d) v[d] = P.v[d][i];
        a->SetTuple(i, v);
      }
      pd->AddArray(a);
    } else if (f == "density") pd->AddArray(scalar("density", n, P.rho));
    else if (f == "pressure") pd->AddArray(scalar("pressure", n, P.p));
    else if (f == "internal_energy") pd->AddArray(scalar("internal_energy", n, P.u));
    else if (f == "sound_speed") pd->AddArray(scalar("sound_speed", n, P.c));
    else if (f == "smoothing_length") pd->AddArray(scalar("smoothing_length", n, P.h));
    else if (f == "mass") pd->AddArray(scalar("mass", n, P.m));
    else if (f == "omega") pd->AddArray(scalar("omega", n, P.omega));
    else if (f == "volume") {
      auto a = scalar("volume", n, P.n);
      for (vtkIdType i = 0; i < n; ++i) a->SetValue(i, 1.0 / P.n[i]);
      pd->AddArray(a);
    } else if (f == "alpha" || f == "kappa") {
      const std::vector<double>& src = f == "alpha" ? P.alpha : P.kappa;
      if (!src.empty()) {
        pd->AddArray(scalar(f.c_str(), n, src));
      } else {
        const auto it = constants_.find(f);
        auto a = scalar(f.c_str(), n, P.h);
        a->Fill(it == constants_.end() ? 0.0 : it->second);
        pd->AddArray(a);
      }
    } else if (f == "material") {
      vtkNew<vtkIntArray> a;
      a->SetName("material");
      a->SetNumberOfTuples(n);
      for (vtkIdType i = 0; i < n; ++i) a->SetValue(i, P.material[i]);
      pd->AddArray(a);
    } else if (f == "id") {
      vtkNew<vtkTypeInt64Array> a;
      a->SetName("id");
      a->SetNumberOfTuples(n);
      for (vtkIdType i = 0; i < n; ++i) a->SetValue(i, P.id[i]);
      pd->AddArray(a);
    } else {
      throw std::logic_error("snapshot field without a writer: " + f);
    }
    for (const auto& info : snapshot_fields())
      if (info.name == f) units->InsertNextValue(f + " [" + info.unit + "]");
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

  AtomicPath ap(file);
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName(ap.temp().c_str());
  w->SetInputData(poly);
  w->SetDataModeToBinary();
  w->SetCompressorTypeToZLib();
  if (w->Write() != 1) throw std::runtime_error("VTK could not write " + ap.temp().string());
  ap.commit();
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
