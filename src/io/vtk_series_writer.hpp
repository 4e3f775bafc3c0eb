#pragma once
// The particle time series ParaView opens: DIR/particles.pvd listing one
// DIR/particles_NNNNN.vtp per snapshot with its time. Each .vtp is written with VTK's XML
// PolyData writer in inline binary mode (zlib): appended mode is not readable by the
// ParaView 5.11 of Debian 12 (docs/output.md). Both files are replaced atomically. The arrays
// are the scene's output.fields (io/snapshot_fields.hpp), written from the particle store's
// field list, and `kind`; the field data says what the snapshot is (SnapshotLabel, and the
// step, its dt and the time), so that a lone .vtp can be read without its run directory.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "diagnostics/run_observer.hpp"

namespace bsph {

// What every snapshot of a run carries as field data, besides its step, dt and time.
struct SnapshotLabel {
  std::string scene;                   // the scene's name
  std::vector<std::string> materials;  // names by the `material` array's id
  double spacing = 0.0;                // the scene's lattice spacing, m
  std::string version;                 // "blastsph 0.x.y (commit ...)"
};

template <int D>
class VtkSeriesWriter final : public RunObserver<D> {
 public:
  // `constants`: values of fields the scene holds constant instead of per particle
  // (alpha, kappa without a switch), written as uniform arrays.
  VtkSeriesWriter(std::filesystem::path dir, std::vector<std::string> fields, std::map<std::string, double> constants = {},
                  SnapshotLabel label = {});
  void on_snapshot(const Particles<D>& P, const StepInfo& info) override;
  void summarize(nlohmann::json& summary, std::vector<std::string>& report) const override;
  // The snapshots written so far (their files stay in the run directory).
  void persist(StateArchive& ar) override {
    ar.section("particle series");
    ar(entries_);
  }

  struct Entry {
    double time;
    std::string file;
    void persist(StateArchive& ar) { ar(time, file); }
  };
  const std::vector<Entry>& entries() const { return entries_; }

  // Writes one snapshot file (also used for the flagged failure snapshot): the reals, then
  // the `buffers` entries that follow them in P (open faces' buffer particles, kind 2).
  void write_vtp(const Particles<D>& P, const StepInfo& info, const std::filesystem::path& file,
                 const std::vector<std::uint8_t>* flags = nullptr, std::size_t buffers = 0) const;

 private:
  void write_pvd() const;
  std::filesystem::path dir_;
  std::vector<std::string> fields_;
  std::map<std::string, double> constants_;
  SnapshotLabel label_;
  std::vector<Entry> entries_;
};

extern template class VtkSeriesWriter<1>;
extern template class VtkSeriesWriter<2>;

}  // namespace bsph
