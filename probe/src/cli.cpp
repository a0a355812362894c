#include "oxfric/probe/cli.hpp"

#include <filesystem>
#include <memory>

#include "oxfric/common/format.hpp"
#include "oxfric/common/log.hpp"
#include "oxfric/common/run_folder.hpp"
#include "oxfric/common/run_info.hpp"
#include "oxfric/common/errors.hpp"
#include "oxfric/common/atomic_file.hpp"
#include "oxfric/common/signals.hpp"
#include "oxfric/probe/crystal.hpp"
#include "oxfric/probe/forcefield.hpp"
#include "oxfric/probe/lammps_engine.hpp"
#include "oxfric/probe/lammps_errors.hpp"
#include "oxfric/probe/plan.hpp"
#include "oxfric/probe/output.hpp"
#include "oxfric/probe/probe.hpp"
#include "oxfric/probe/scan_state.hpp"
#include "oxfric/probe/scene.hpp"

namespace oxfric::probe {

namespace {
struct Options {
  std::string scene, forcefield, out;
  bool resume = false, overwrite = false;  // state on disk (docs/probe.md)
  double checkpoint_interval = 1.0;        // s between writes of scan_points.csv
};

constexpr const char* kPointsFile = "scan_points.csv";
constexpr const char* kInterruptedFile = "interrupted.yaml";

// The probe's folder (common/run_folder.hpp): probe.yaml is written only by a completed probe
// (one without a status key predates it and is complete too); scan_points.csv is what
// --resume continues from.
FolderRules probe_folder_rules() {
  FolderRules r;
  r.outputs = {"probe.yaml", kInterruptedFile, kPointsFile, "curves.csv", "curves.h5",
               "fig2.png", "scan2d.csv", "lammps.log"};
  r.status_file = "probe.yaml";
  r.completed_statuses = {"completed"};
  r.default_status = "completed";
  r.state_file = kPointsFile;
  r.state_identity = [](const std::string& path) { return RunIdentity::parse(read_scan_points(path).identity); };
  r.drop_on_resume = {kInterruptedFile};
  return r;
}

void write_interrupted(const std::string& path, int sig, const ScanState& st, const RunInfo& run) {
  YAML::Emitter o;
  o << YAML::BeginMap;
  o << YAML::Key << "schema" << YAML::Value << "oxfric/probe-interrupted";
  o << YAML::Key << "version" << YAML::Value << 1;
  o << YAML::Key << "status" << YAML::Value << "interrupted";
  o << YAML::Key << "signal" << YAML::Value << sig;
  o << YAML::Key << "scan_points_completed" << YAML::Value << st.completed;
  o << YAML::Key << "scan_points" << YAML::Value << kPointsFile;
  o << YAML::Key << "resume" << YAML::Value << "the same command line plus --resume";
  run.emit(o);
  o << YAML::EndMap;
  write_file_atomic(path, std::string(o.c_str()) + "\n");
}
}  // namespace

void add_command(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  auto* sub = app.add_subcommand(
      "probe",
      "Stage 1: LAMMPS surface-potential probe. Builds two rigid corundum-type slabs from a CIF,\n"
      "scans the upper one in z to the first minimum of the slab-slab interaction energy, then in\n"
      "x and y at that height, and fits k_x, k_y (eV/A^2) with GSL. Writes DIR/probe.yaml,\n"
      "curves.csv, curves.h5, fig2.png and lammps.log. Runs under 'mpirun -np N' too.");
  sub->footer("Before any LAMMPS work the run is planned (atoms, energy evaluations, memory) and "
              "refused past the scene's limits (limits: {max_atoms, max_evaluations, "
              "max_memory_fraction}).\n" + std::string(exit_code_help()) +
              " SIGINT/SIGTERM (130/143) end the probe after the current scan point, leaving "
              "DIR/scan_points.csv (every completed point) and DIR/interrupted.yaml; continue with "
              "--resume (also after kill -9). One probe per folder: a folder with a completed probe "
              "of the same inputs is already complete (exit 0); other contents are refused unless "
              "--resume or --overwrite.");
  sub->add_option("--scene", opt->scene, "Probe scene YAML (e.g. data/scenes/probe-small.yaml)")
      ->required();
  sub->add_option("--forcefield", opt->forcefield,
                  "Force-field YAML; overrides the scene's 'forcefield'");
  sub->add_option("--out", opt->out, "Output folder")->required();
  auto* resume = sub->add_flag("--resume", opt->resume,
                               "Continue the probe in --out from its scan_points.csv (same inputs)");
  sub->add_flag("--overwrite", opt->overwrite, "Replace whatever probe --out holds")->excludes(resume);
  sub->add_option("--checkpoint-interval", opt->checkpoint_interval,
                  "Seconds of scanning between writes of DIR/scan_points.csv (default 1; 0: after "
                  "every point; a signal and the end always write it)")
      ->check(CLI::NonNegativeNumber);
  sub->callback([opt] {
    require_output_folder(opt->out, "--out");
    const int rank = ensure_mpi();
    if (rank != 0) set_log_level(LogLevel::quiet);
    RunInfo run("probe");
    set_stage("probe: reading the scene " + opt->scene);
    ProbeScene scene = read_probe_scene(opt->scene);
    const std::string ff = opt->forcefield.empty() ? scene.forcefield_path : opt->forcefield;
    // Every input is read and the plan checked before LAMMPS starts; the CIF first, so that
    // a broken crystal is blamed on the CIF and not on the force field that cannot match it.
    set_stage("probe: reading the crystal " + scene.cif_path);
    const Crystal crystal = read_crystal(scene.cif_path);
    set_stage("probe: reading the force field " + ff);
    const ForceField forcefield = read_forcefield(ff);
    const Interaction interaction =
        scene.interaction_override
            ? read_interaction(*scene.interaction_override, &forcefield.interaction)
            : forcefield.interaction;
    const ProbePlan plan = plan_probe(scene, crystal, forcefield, interaction);
    run.add_input("scene", opt->scene);
    run.add_input("crystal", scene.cif_path);
    run.add_input("forcefield", ff);
    run.log_header();
    log_info(plan.describe());
    // --- state on disk (docs/probe.md): one run per folder (rank 0 holds the lock and decides
    // what the folder's contents mean), already complete, resume from the scan points ---
    install_stop_signals();
    namespace fs = std::filesystem;
    const RunIdentity identity = RunIdentity::from_info(&run);
    const std::string points_path = (fs::path(opt->out) / kPointsFile).string();
    std::unique_ptr<FolderLock> lock;
    std::string verdict = "fresh", recorded, refusal;
    if (rank == 0) {
      try {
        lock = std::make_unique<FolderLock>(opt->out, "probe run");
        FolderOptions fo;
        fo.resume = opt->resume;
        fo.overwrite = opt->overwrite;
        const FolderVerdict v = prepare_run_folder(opt->out, identity, fo, probe_folder_rules());
        if (v == FolderVerdict::already_complete) verdict = "complete";
        if (v == FolderVerdict::resume) {
          verdict = "resume";
          recorded = scan_points_text(read_scan_points(points_path));
        }
      } catch (...) {  // the other ranks wait for the verdict
        if (mpi_size() > 1) broadcast_string("refused");
        throw;
      }
    }
    verdict = mpi_size() > 1 ? broadcast_string(verdict) : verdict;
    if (verdict == "refused") throw InputError(opt->out, "", "refused by rank 0 (its message says why)");
    if (verdict == "complete") {
      log_info(opt->out + ": already complete (a completed probe of the same inputs); nothing to do");
      return;
    }
    ScanState state;
    state.path = points_path;
    state.write = rank == 0;
    state.interval = opt->checkpoint_interval;
    state.file.identity = identity.text();
    state.file.mpi_ranks = mpi_size();
    if (verdict == "resume") {
      const ScanPointsFile f = parse_scan_points(broadcast_string(recorded), points_path);
      state.file.points = f.points;
      log_info(strprintf("resuming from %s: %zu scan points done", points_path.c_str(), f.points.size()));
      if (f.mpi_ranks != state.file.mpi_ranks)
        log_warn(strprintf("resuming with %d MPI ranks, the points were computed with %d: the energies "
                           "agree to rounding, not bitwise", state.file.mpi_ranks, f.mpi_ranks));
    }
    // --- end state on disk ---
    const OutputFiles files = output_files(opt->out);
    log_info("LAMMPS log: " + files.lammps_log);
    set_stage("probe: LAMMPS energy scans", plan.memory_bytes);
    ProbeResult r;
    try {
      const LammpsErrorGuard guard(files.lammps_log);  // LAMMPS errors reach stderr, exit 3
      r = run_probe(scene, ff, files.lammps_log, &state);
    } catch (const Interrupted& e) {  // at a point boundary: the points so far are on disk
      if (rank == 0) write_interrupted((fs::path(opt->out) / kInterruptedFile).string(), e.signal_number(), state, run);
      log_warn(strprintf("interrupted by signal %d after %ld scan points: %s and %s written; continue with "
                         "--resume", e.signal_number(), state.completed, points_path.c_str(), kInterruptedFile));
      throw;
    }
    set_stage("probe: writing " + opt->out);
    run.extra.emplace_back("mpi_ranks", std::to_string(r.mpi_ranks));
    if (state.replayed > 0) run.extra.emplace_back("resumed_scan_points", std::to_string(state.replayed));
    r.persist_time_s = state.persist_seconds;
    if (rank == 0) {
      write_outputs(r, files, run);
      log_info(strprintf("scan points (%ld computed) written to %s in %.3g s (%.2g %% of the scans)",
                         r.computed_points, points_path.c_str(), state.persist_seconds,
                         100.0 * state.persist_seconds / std::max(r.scan_time_s, 1e-9)));
      log_info("wrote " + files.probe_yaml + strprintf(" (%.1f s)", run.clock.seconds()));
    }
  });
}

}  // namespace oxfric::probe
