#include "walls_vtp_writer.hpp"

#include <stdexcept>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataWriter.h>

namespace bsph::geom {
namespace {

void write(const std::filesystem::path& file, vtkPolyData* pd) {
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName(file.c_str());
  w->SetInputData(pd);
  w->SetDataModeToBinary();
  if (w->Write() != 1) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

void write_walls_vtp(const std::filesystem::path& file, const WallParticles& p) {
  const auto n = static_cast<vtkIdType>(p.size());
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkDoubleArray> normal;
  normal->SetName("normal");
  normal->SetNumberOfComponents(3);
  normal->SetNumberOfTuples(n);
  vtkNew<vtkIntArray> layer, obstacle;
  layer->SetName("layer"), obstacle->SetName("obstacle");
  layer->SetNumberOfTuples(n), obstacle->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> corner, kind;
  corner->SetName("corner");
  corner->SetNumberOfTuples(n);
  kind->SetName("kind");  // 1 = wall, as in the solver's snapshots (0 fluid, 2 buffer)
  kind->SetNumberOfTuples(n);
  kind->Fill(1);
  for (vtkIdType i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    pts->SetPoint(i, p.x[k], p.y[k], 0.0);
    verts->InsertNextCell(1, &i);
    normal->SetTuple3(i, p.nx[k], p.ny[k], 0.0);
    layer->SetValue(i, p.layer[k]);
    obstacle->SetValue(i, p.obstacle[k]);
    corner->SetValue(i, p.corner[k]);
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetVerts(verts);
  pd->GetPointData()->AddArray(normal);
  pd->GetPointData()->SetNormals(normal);
  pd->GetPointData()->AddArray(layer);
  pd->GetPointData()->AddArray(obstacle);
  pd->GetPointData()->AddArray(corner);
  pd->GetPointData()->AddArray(kind);
  write(file, pd);
}

void write_obstacles_vtp(const std::filesystem::path& file, const std::vector<Obstacle>& obstacles) {
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> id, hole;
  id->SetName("obstacle"), hole->SetName("hole");
  auto ring = [&](const Ring& r, int oid, int is_hole) {
    const vtkIdType first = pts->GetNumberOfPoints();
    for (const Vec2& v : r) pts->InsertNextPoint(v.x, v.y, 0.0);
    lines->InsertNextCell(static_cast<vtkIdType>(r.size() + 1));
    for (std::size_t k = 0; k < r.size(); ++k) lines->InsertCellPoint(first + static_cast<vtkIdType>(k));
    lines->InsertCellPoint(first);  // closed
    id->InsertNextValue(oid), hole->InsertNextValue(is_hole);
  };
  for (const Obstacle& o : obstacles) {
    ring(o.outer, o.id, 0);
    for (const Ring& h : o.holes) ring(h, o.id, 1);
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetLines(lines);
  pd->GetCellData()->AddArray(id);
  pd->GetCellData()->AddArray(hole);
  write(file, pd);
}

}  // namespace bsph::geom
