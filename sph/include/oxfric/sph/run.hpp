#pragma once
// One sliding simulation: params.yaml + scene -> series.csv + summary.yaml.
#include <string>
#include <vector>

#include "oxfric/coarsegrain/params.hpp"
#include "oxfric/sph/scene.hpp"
#include "oxfric/sph/solver.hpp"

namespace oxfric {
struct RunInfo;
}

namespace oxfric::sph {

// What the scene and the parameters make: the model, the bodies and derived numbers.
struct RunSetup {
  Model model;
  System system;
  double h = 0;            // smoothing length, m
  double period = 0;       // lattice period along the sliding direction, m
  double K_z = 0;          // N/m
  std::string K_z_source;  // "params.yaml K_z entry" or "kz_over_kx * K_x"
};
// Refuses (InputError naming the scene key) when h <= initial gap, and on inconsistent params.
RunSetup make_setup(const coarsegrain::Params& params, const Scene& scene,
                 const std::string& params_file = "");

// Mean, block error over whole lattice periods, RMS and peak of one series.
struct SeriesStats {
  double mean = 0, error = 0, rms = 0, peak = 0;
  long samples = 0, blocks = 0;
};
// Accumulates samples into blocks of fixed length in sliding distance.
class BlockAverager {
 public:
  explicit BlockAverager(double block_length) : length_(block_length) {}
  void add(double distance_in_window, double value);
  // Statistics over completed blocks only (the mean over whole blocks, its standard error).
  SeriesStats stats() const;
  long completed_blocks() const;
  std::vector<double> block_means() const;  // completed blocks
  void close() { closed_ = true; }           // the block in progress counts as complete

 private:
  double length_;
  std::vector<double> sum_;
  std::vector<long> n_;
  double sum2_ = 0, peak_ = 0;
  long count_ = 0;
  long current_ = -1;
  bool closed_ = false;
};

struct RunResult {
  SeriesStats friction, normal, cof;
  double cof_ratio_of_means = 0, cof_ratio_of_means_error = 0;
  long outputs = 0, steps = 0, sub_steps = 0;
  double dt = 0;
  StableStep stable;
  double wall_s = 0, pairs_per_s = 0, steps_per_s = 0, neighbours_per_particle = 0;
  double memory_bytes = 0;
  long clamps = 0;
  bool stopped_on_target = false;
  std::string status;
};

// Runs and writes OUT/series.csv and OUT/summary.yaml (atomically). On a blow-up writes
// OUT/last_good_state.csv and the series so far, then rethrows the RunError.
RunResult run_friction(const coarsegrain::Params& params, const Scene& scene,
                       const std::string& out_dir, RunInfo* info = nullptr,
                       const std::string& params_file = "");

}  // namespace oxfric::sph
