#pragma once
// The probe's state on disk (docs/probe.md "State on disk"): every completed scan point
// (which scan, the displacement of the upper object, the energy) in RUN/scan_points.csv,
// rewritten atomically (temporary + rename) together with the identity of the inputs (content
// hashes of the scene, crystal and force field) after a point when `interval` seconds have
// passed since the last write (0: after every point), at a stop signal and at the end. A resumed probe replays the recorded points
// in order instead of computing them (checking that the scan asks for the same displacements,
// bitwise) and computes the rest; the engine restores the straight scan's neighbour lists
// (lammps_engine.hpp), so the energies and everything fitted from them are bitwise those of
// an uninterrupted probe on one rank.
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace oxfric::probe {

class LammpsEnergy;

struct ScanPoint {
  std::string scan;   // "z", "x", "y", "2d"
  Eigen::Vector3d d;  // displacement of the upper object from its stored position, Å
  double energy = 0;  // eV
};

// The file's contents: the identity text (RunIdentity::text()), the MPI ranks that computed
// the points, the points.
struct ScanPointsFile {
  std::string identity;
  int mpi_ranks = 1;
  std::vector<ScanPoint> points;
};
std::string scan_points_text(const ScanPointsFile& f);
// InputError naming the file (and the line) if it is not a scan-points file.
ScanPointsFile parse_scan_points(const std::string& text, const std::string& path);
ScanPointsFile read_scan_points(const std::string& path);

// What run_probe does with its points: where to write them (rank 0; "" = nowhere) and the
// points of a resumed run.
struct ScanState {
  std::string path;             // RUN/scan_points.csv
  bool write = true;            // this rank writes (rank 0)
  double interval = 0;          // s between writes (0: after every point)
  ScanPointsFile file;          // identity and ranks of this run; points: those to replay
  long replayed = 0;            // out: points taken from the file
  long completed = 0;           // out: points done (replayed + computed)
  double persist_seconds = 0;   // out: time spent writing the file
};

// The scans' one way to an energy: replays the recorded points, computes (and persists) the
// others, and ends the run at a point boundary when a stop signal came (Interrupted, after
// the points so far are on disk). Testing aids (docs/probe.md): OXFRIC_TEST_KILL_AT_POINT=N,
// OXFRIC_TEST_SIGNAL_AT_POINT=N:SIG after the N-th point.
class ScanPoints {
 public:
  ScanPoints(LammpsEnergy& engine, ScanState* state);
  double energy_at(const char* scan, const Eigen::Vector3d& d);
  // Writes the points not yet on disk (the end of the scans).
  void flush();

 private:
  void write();
  LammpsEnergy& engine_;
  ScanState* state_;
  std::vector<ScanPoint> recorded_;
  std::size_t next_ = 0;
  std::string rows_;  // the file's point lines so far
  std::size_t written_ = 0;  // points on disk
  double since_write_ = 0;   // s of scanning since the last write
};

}  // namespace oxfric::probe
