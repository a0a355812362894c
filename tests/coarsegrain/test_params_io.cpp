// params.yaml: the contract with the SPH stage. Round trip, and a strict reader.
#include "oxfric/coarsegrain/cli.hpp"
#include "oxfric/coarsegrain/coarsegrain.hpp"
#include "oxfric/coarsegrain/params.hpp"
#include "oxfric/common/errors.hpp"
#include "test_util.hpp"

using namespace oxfric;
using namespace oxfric::coarsegrain;
using namespace cgtest;

namespace {
std::string write_a3000(const fs::path& dir) {
  Options o;
  o.k_files = {preset()};
  o.system = system_file("A3000");
  o.out = (dir / "params.yaml").string();
  return run(o).at(0);
}

void expect_reader_error(const std::string& path, const std::string& key,
                         const std::string& what) {
  try {
    read_params(path);
    ADD_FAILURE() << "read_params accepted a bad file (expected key '" << key << "')";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_TRUE(contains(e.what(), what)) << "'" << what << "' not in: " << e.what();
  }
}
}  // namespace

TEST(coarsegrain_Params, RoundTripKeepsEveryValue) {
  auto dir = temp_dir();
  SystemSpec s = load_system(system_file("F1500"));
  Material m = load_material_named(data("materials"), s.material, s.file, "material");
  std::vector<KSource> src{load_k_source(preset())};
  const KSource* which = nullptr;
  const KEntry& k = select_k(src, s, &which);
  Params p = coarse_grain(s, m, k, *which, UnitConvention::codata);
  std::string path = (dir / "p.yaml").string();
  write_params(p, path);
  Params q = read_params(path);
  EXPECT_EQ(q.system, "F1500");
  EXPECT_EQ(q.formula, "Fe2O3");
  EXPECT_EQ(q.metal, "Fe");
  EXPECT_EQ(q.material_name, "alpha-Fe2O3");
  EXPECT_EQ(q.M_CG.value, p.M_CG.value);  // numbers are written to round-trip exactly
  EXPECT_EQ(q.K_x.value, p.K_x.value);
  EXPECT_EQ(q.K_x.error, p.K_x.error);
  EXPECT_EQ(q.K_y.value, p.K_y.value);
  EXPECT_EQ(q.K_x_other.value, p.K_x_other.value);
  EXPECT_EQ(q.K_y_other.error, p.K_y_other.error);
  EXPECT_EQ(q.k_atom_x.value, p.k_atom_x.value);
  EXPECT_EQ(q.K.value, p.K.value);
  EXPECT_EQ(q.K.source, p.K.source);
  EXPECT_EQ(q.density.value, p.density.value);
  EXPECT_EQ(q.shear_modulus.value, p.shear_modulus.value);
  EXPECT_EQ(q.bulk_modulus.value, p.bulk_modulus.value);
  EXPECT_EQ(q.bulk_modulus.source, p.bulk_modulus.source);
  EXPECT_EQ(q.a, p.a);
  EXPECT_EQ(q.b1, p.b1);
  EXPECT_EQ(q.b2, p.b2);
  EXPECT_EQ(q.c, p.c);
  EXPECT_EQ(q.lattice_source, p.lattice_source);
  EXPECT_EQ(q.n_x, 1500);
  EXPECT_EQ(q.n_z, 550);
  ASSERT_EQ(q.K_z.size(), p.K_z.size());
  for (std::size_t i = 0; i < q.K_z.size(); ++i) {
    EXPECT_EQ(q.K_z[i].kz_over_kx, p.K_z[i].kz_over_kx);
    EXPECT_EQ(q.K_z[i].K_z, p.K_z[i].K_z);
  }
  EXPECT_EQ(q.unit_convention, "codata");
  EXPECT_NEAR(q.eV_per_A2_in_N_per_m, 16.02176634, 1e-12);
  EXPECT_EQ(q.other_unit_convention, "paper");
  EXPECT_EQ(q.other_eV_per_A2_in_N_per_m, 16.0);
  for (int d = 0; d < 3; ++d) {
    EXPECT_EQ(q.l_a[d], p.l_a[d]);
    EXPECT_EQ(q.l_b[d], p.l_b[d]);
    EXPECT_EQ(q.l_c[d], p.l_c[d]);
  }
  EXPECT_EQ(q.spacing_a, p.spacing_a);
  EXPECT_EQ(q.spacing_b, p.spacing_b);
  EXPECT_EQ(q.spacing_c, p.spacing_c);
  EXPECT_EQ(q.initial_gap, p.initial_gap);
  for (auto [a, b] : {std::pair<BodyLattice, BodyLattice>{q.slider, p.slider},
                      std::pair<BodyLattice, BodyLattice>{q.substrate, p.substrate}}) {
    EXPECT_EQ(a.N_x, b.N_x);
    EXPECT_EQ(a.N_y, b.N_y);
    EXPECT_EQ(a.N_z, b.N_z);
    EXPECT_EQ(a.N_CG, b.N_CG);
    EXPECT_EQ(a.L_x, b.L_x);
    EXPECT_EQ(a.L_y, b.L_y);
    EXPECT_EQ(a.L_z, b.L_z);
    EXPECT_EQ(a.span_x, b.span_x);
    EXPECT_EQ(a.span_y, b.span_y);
    EXPECT_EQ(a.span_z, b.span_z);
  }
  EXPECT_EQ(q.k_source_kind, "preset");
  EXPECT_EQ(q.k_source_path, preset());
  EXPECT_EQ(q.k_source_hash, p.k_source_hash);
}

TEST(coarsegrain_Params, FileHoldsTheIssueInterfaceKeys) {
  auto dir = temp_dir();
  std::string text = read(write_a3000(dir));
  for (const char* key : {"\nM_CG: {value:", "\nK_x: {value:", "\nK_y: {value:",
                          "\nN_CG: {slider: 4000, substrate: 25000}", "\nschema: oxfric/params",
                          "\nversion: 1", "\nrun:", "\ninitial_gap:", "\nparticle_spacing:"})
    EXPECT_TRUE(contains(text, key)) << key;
  EXPECT_TRUE(contains(text, "unit: kg")) << text;
  EXPECT_TRUE(contains(text, "unit: N/m"));
}

TEST(coarsegrain_Params, ReaderRejectsUnknownKeys) {
  auto dir = temp_dir();
  std::string path = write_a3000(dir);
  std::string good = read(path);
  write(path, replace(good, "\nK_x:", "\nK_q: {value: 1, unit: N/m}\nK_x:"));
  expect_reader_error(path, "K_q", "unknown key");
  write(path, replace(good, "  N_CG: 4000\n", "  N_CG: 4000\n  N_cg: 4000\n"));
  expect_reader_error(path, "slider.N_cg", "unknown key");
  write(path, replace(good, "K_x: {value:", "K_x: {typo: 1, value:"));
  expect_reader_error(path, "K_x.typo", "unknown key");
}

TEST(coarsegrain_Params, ReaderRejectsMissingKeysNamingTheExpectedUnit) {
  auto dir = temp_dir();
  std::string path = write_a3000(dir);
  std::string good = read(path);
  auto drop_line = [&](const std::string& start) {
    auto pos = good.find(start);
    EXPECT_NE(pos, std::string::npos) << start;
    auto end = good.find('\n', pos + 1);
    std::string t = good;
    t.erase(pos, end - pos);
    return t;
  };
  write(path, drop_line("\nM_CG:"));
  expect_reader_error(path, "M_CG", "'kg'");
  write(path, drop_line("\ninitial_gap:"));
  expect_reader_error(path, "initial_gap", "'m'");
  write(path, drop_line("\n  bulk_modulus:"));
  expect_reader_error(path, "material.bulk_modulus", "'Pa'");
  write(path, drop_line("\nN_CG:"));
  expect_reader_error(path, "N_CG", "missing");
}

TEST(coarsegrain_Params, ReaderRejectsWrongUnits) {
  auto dir = temp_dir();
  std::string path = write_a3000(dir);
  std::string good = read(path);
  write(path, replace(good, "unit: kg,", "unit: ug,"));
  expect_reader_error(path, "M_CG.unit", "expected 'kg'");
  write(path, replace(good, "unit: kg/m^3", "unit: g/cm^3"));
  expect_reader_error(path, "material.density.unit", "expected 'kg/m^3'");
  write(path, replace(replace(good, "\nK_y: {value:", "\nK_yy: {value:"), "\nK_x: {value:", "\nK_x: {value:"));
  expect_reader_error(path, "K_y", "'N/m'");
}

TEST(coarsegrain_Params, ReaderChecksSchemaVersionAndCounts) {
  auto dir = temp_dir();
  std::string path = write_a3000(dir);
  std::string good = read(path);
  write(path, replace(good, "version: 1\n", "version: 2\n"));
  expect_reader_error(path, "version", "unsupported version 2");
  write(path, replace(good, "schema: oxfric/params", "schema: oxfric/probe"));
  expect_reader_error(path, "schema", "oxfric/params");
  write(path, replace(good, "  N_CG: 4000\n", "  N_CG: 4001\n"));
  expect_reader_error(path, "slider.N_CG", "N_x N_y N_z = 4000");
}
