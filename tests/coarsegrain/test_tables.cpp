// Reproduction of the paper's Tables 1-3 from the shipped data files (paper-k preset,
// data/materials, data/systems). Reference numbers: paper_tables.yaml beside this file.
//
// "To the digits printed" is tested as: within one unit of the last printed digit. The
// paper's tables are truncated, not rounded (e.g. A3000 K_x = 8.08808/3 = 2.696027 is printed
// 2.69602), so a rounded comparison would be stricter than the paper itself.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "oxfric/coarsegrain/coarsegrain.hpp"
#include "oxfric/common/units.hpp"
#include "test_util.hpp"

using namespace oxfric::coarsegrain;
using namespace cgtest;

namespace {
const char* kSystems[] = {"A1000", "A1500", "A3000", "F1000", "F1500", "F3000"};

YAML::Node tables() {
  static YAML::Node t = YAML::LoadFile((source_dir() / "tests/coarsegrain/paper_tables.yaml").string());
  return t;
}

Params params_for(const std::string& name, UnitConvention u) {
  SystemSpec s = load_system(system_file(name));
  Material m = load_material_named(data("materials"), s.material, s.file, "material");
  std::vector<KSource> src{load_k_source(preset())};
  const KSource* which = nullptr;
  const KEntry& k = select_k(src, s, &which);
  return coarse_grain(s, m, k, *which, u);
}

// The K in the paper's unit (1e-3 N/m) under the paper's factor 16.0 and under CODATA.
struct Ks {
  double x_paper, y_paper, x_codata, y_codata;
};
Ks springs(const std::string& name) {
  Params p = params_for(name, UnitConvention::codata);
  EXPECT_EQ(p.unit_convention, "codata");
  EXPECT_EQ(p.other_unit_convention, "paper");
  return {p.K_x_other.value / 1e-3, p.K_y_other.value / 1e-3, p.K_x.value / 1e-3,
          p.K_y.value / 1e-3};
}
}  // namespace

TEST(coarsegrain_Table1, ParticleCountsAndCantileverSpringAreTheSystemInputs) {
  for (const char* name : kSystems) {
    YAML::Node row = tables()["table1"][name];
    Params p = params_for(name, UnitConvention::codata);
    EXPECT_EQ(p.n_x, row["n_x"].as<int>()) << name;
    EXPECT_EQ(p.n_y, row["n_y"].as<int>()) << name;
    EXPECT_EQ(p.n_z, row["n_z"].as<int>()) << name;
    EXPECT_NEAR(p.K.value / 1e-3, row["K"].as<double>(), 1e-9) << name;
    ASSERT_EQ(p.K_z.size(), 12u) << name;
    for (std::size_t i = 0; i < 12; ++i) {
      EXPECT_NEAR(p.K_z[i].kz_over_kx, 0.01 * (i + 1), 1e-12);
      EXPECT_NEAR(p.K_z[i].K_z, 0.01 * (i + 1) * p.K_x.value, 1e-15);
    }
  }
}

// Table 1 used 16.0 N/m per eV/A^2. Fe2O3's k come from its F1000 row (see the preset), so
// F1000 is exact by construction and F1500/F3000 check the 1/n law to the printed digits.
TEST(coarsegrain_Table1, Fe2O3SpringsWithPaperFactorToTheDigitsPrinted) {
  for (const char* name : {"F1000", "F1500", "F3000"}) {
    YAML::Node row = tables()["table1"][name];
    Ks k = springs(name);
    std::printf("  %s paper factor 16.0: K_x = %.6f (table %.5f), K_y = %.6f (table %.5f)\n",
                name, k.x_paper, row["K_x"].as<double>(), k.y_paper, row["K_y"].as<double>());
    EXPECT_NEAR(k.x_paper, row["K_x"].as<double>(), 1e-5 + 1e-12) << name;
    EXPECT_NEAR(k.y_paper, row["K_y"].as<double>(), 1e-5 + 1e-12) << name;
  }
}

// Al2O3's k are the text's 0.5055 and 1.4943 (4 decimals); Table 1 prints K with more digits
// than that k carries. With a truncated k the table's K lies within 16.0 * 1e-4 / n of ours.
TEST(coarsegrain_Table1, Al2O3SpringsWithPaperFactorWithinThePrecisionOfThePrintedK) {
  for (const char* name : {"A1000", "A1500", "A3000"}) {
    YAML::Node row = tables()["table1"][name];
    const int n = row["n_x"].as<int>();
    Ks k = springs(name);
    const double tol = 16.0 * 1e-4 / n / 1e-3 + 1e-5;  // one unit of k's last digit + one of K's
    std::printf("  %s paper factor 16.0: K_x = %.6f (table %.5f), K_y = %.6f (table %.5f), "
                "tolerance %.5f\n",
                name, k.x_paper, row["K_x"].as<double>(), k.y_paper, row["K_y"].as<double>(), tol);
    EXPECT_NEAR(k.x_paper, row["K_x"].as<double>(), tol) << name;
    EXPECT_NEAR(k.y_paper, row["K_y"].as<double>(), tol) << name;
    EXPECT_LE(k.x_paper, row["K_x"].as<double>()) << "a truncated k gives a K below the table's";
    EXPECT_LE(k.y_paper, row["K_y"].as<double>());
  }
}

// The table's Al2O3 K imply k = K n / 16.0 = 0.505505, 1.494386: the k that coarse_grain()
// takes from the preset (k_atom in params) is these truncated to 4 decimals, the text's 0.5055
// and 1.4943 (1.494386 would round to 1.4944), in all three rows; and K = 16.0 k / n maps it
// back onto the table's K within that truncation.
TEST(coarsegrain_Table1, CoarseGrainedKIsTheKTheTableImpliesTruncated) {
  for (const char* name : {"A1000", "A1500", "A3000"}) {
    YAML::Node row = tables()["table1"][name];
    const int n = row["n_x"].as<int>();
    const Params p = params_for(name, UnitConvention::paper);
    const double kx = row["K_x"].as<double>() * 1e-3 * n / 16.0;
    const double ky = row["K_y"].as<double>() * 1e-3 * n / 16.0;
    EXPECT_NEAR(p.k_atom_x.value, std::floor(kx * 1e4 + 1e-9) / 1e4, 1e-12) << name << " k_x " << kx;
    EXPECT_NEAR(p.k_atom_y.value, std::floor(ky * 1e4 + 1e-9) / 1e4, 1e-12) << name << " k_y " << ky;
    EXPECT_NEAR(p.K_x.value * n / 16.0, p.k_atom_x.value, 1e-12) << name;
    EXPECT_NEAR(p.K_y.value * n / 16.0, p.k_atom_y.value, 1e-12) << name;
  }
  // Fe2O3: the k is the F1000 row's quotient, every digit kept, so each row gives its table K
  for (const char* name : {"F1000", "F1500", "F3000"}) {
    YAML::Node row = tables()["table1"][name];
    const int n = row["n_x"].as<int>();
    const Params p = params_for(name, UnitConvention::paper);
    EXPECT_NEAR(p.k_atom_x.value, row["K_x"].as<double>() * 1e-3 * n / 16.0, 16 * 1e-5 * 1e-3 * n / 16.0 + 1e-12) << name;
    EXPECT_NEAR(p.k_atom_y.value, row["K_y"].as<double>() * 1e-3 * n / 16.0, 16 * 1e-5 * 1e-3 * n / 16.0 + 1e-12) << name;
  }
}

// The unit-factor question: exact CODATA (default) gives K 0.136 % above Table 1.
TEST(coarsegrain_Table1, CodataFactorIsTheDefaultAndSits0136PercentAboveTheTable) {
  const double ratio = 16.02176634 / 16.0;
  for (const char* name : kSystems) {
    YAML::Node row = tables()["table1"][name];
    Ks k = springs(name);
    std::printf("  %s CODATA 16.02177: K_x = %.5f, K_y = %.5f | paper 16.0: K_x = %.5f, "
                "K_y = %.5f | Table 1: %.5f, %.5f\n",
                name, k.x_codata, k.y_codata, k.x_paper, k.y_paper, row["K_x"].as<double>(),
                row["K_y"].as<double>());
    EXPECT_NEAR(k.x_codata / k.x_paper, ratio, 1e-12);
    EXPECT_NEAR(k.y_codata / k.y_paper, ratio, 1e-12);
    EXPECT_NEAR(k.x_codata / row["K_x"].as<double>() - 1, 1.36e-3, 1.2e-4) << name;
    EXPECT_NEAR(k.y_codata / row["K_y"].as<double>() - 1, 1.36e-3, 1.2e-4) << name;
  }
  Params p = params_for("A3000", UnitConvention::paper);
  EXPECT_EQ(p.unit_convention, "paper");
  EXPECT_EQ(p.eV_per_A2_in_N_per_m, 16.0);
  EXPECT_EQ(p.other_unit_convention, "codata");
  EXPECT_NEAR(p.other_eV_per_A2_in_N_per_m, 16.02176634, 1e-12);
}

TEST(coarsegrain_Table1, SpringErrorsPropagateFromK) {
  Params p = params_for("A1500", UnitConvention::codata);
  const double f = oxfric::units::eV_per_A2_in_N_per_m;
  EXPECT_NEAR(p.K_x.error, 0.005055 * f / 1500, 1e-15);
  EXPECT_NEAR(p.K_y.error, 0.014943 * f / 1500, 1e-15);
  EXPECT_NEAR(p.K_x_other.error, 0.005055 * 16.0 / 1500, 1e-15);
  EXPECT_NEAR(p.K_x.error / p.K_x.value, p.k_atom_x.error / p.k_atom_x.value, 1e-12);
}

// M_CG with IUPAC standard atomic weights: 0.016 % (Al2O3) and 0.034 % (Fe2O3) below Table 1.
// The paper does not say which masses it used; no standard set reproduces its last digits
// (its rows imply 611.86 u and 958.45 u per cell; IUPAC gives 611.76 u and 958.12 u).
TEST(coarsegrain_Table1, ParticleMassWithin0p04PercentButNotToThePrintedDigits) {
  for (const char* name : kSystems) {
    YAML::Node row = tables()["table1"][name];
    Params p = params_for(name, UnitConvention::codata);
    double ours = p.M_CG.value / 1e-15;
    double table = row["M_CG"].as<double>();
    std::printf("  %s M_CG = %.5f (table %.5f, %+.3f %%)\n", name, ours, table,
                100 * (ours / table - 1));
    EXPECT_NEAR(ours / table, 1.0, 4e-4) << name;
    EXPECT_LT(ours, table) << name;
  }
  // The 1/n^2 scaling is the table's own, to its digits.
  for (const char* fam : {"A", "F"}) {
    double m1000 = params_for(std::string(fam) + "1000", UnitConvention::codata).M_CG.value;
    double m3000 = params_for(std::string(fam) + "3000", UnitConvention::codata).M_CG.value;
    EXPECT_NEAR(m3000 / m1000, 9.0, 1e-12);
  }
}

TEST(coarsegrain_Table3, ParticleNumbersExactly) {
  for (const char* name : kSystems) {
    YAML::Node row = tables()["table3"][name];
    Params p = params_for(name, UnitConvention::codata);
    for (auto [body, b] : {std::pair<const char*, BodyLattice>{"slider", p.slider},
                           std::pair<const char*, BodyLattice>{"substrate", p.substrate}}) {
      EXPECT_EQ(b.N_x, row[body]["N_x"].as<int>()) << name << " " << body;
      EXPECT_EQ(b.N_y, row[body]["N_y"].as<int>()) << name << " " << body;
      EXPECT_EQ(b.N_z, row[body]["N_z"].as<int>()) << name << " " << body;
      EXPECT_EQ(b.N_CG, row[body]["N_CG"].as<long>()) << name << " " << body;
    }
  }
}

// Table 2 has one row per oxide. L_z = (N_z - 1) n_z c, L_y = (N_y - 1.5) n_y b2,
// L_x = (N_x - 1.5) n_x (a + |b1|) with the n = 1000 counts reproduce it within two units of
// the last printed digit (the paper's own rounding is not consistent: 24.1098 is printed
// 24.109, 6.4305 is printed 6.431, 44.2085 is printed 44.207).
TEST(coarsegrain_Table2, ExtentsOfTheN1000SystemsWithinTwoUnitsOfTheLastDigit) {
  for (auto [name, oxide] : {std::pair<const char*, const char*>{"A1000", "Al2O3"},
                             std::pair<const char*, const char*>{"F1000", "Fe2O3"}}) {
    YAML::Node row = tables()["table2"][oxide];
    Params p = params_for(name, UnitConvention::codata);
    for (auto [body, b] : {std::pair<const char*, BodyLattice>{"slider", p.slider},
                           std::pair<const char*, BodyLattice>{"substrate", p.substrate}}) {
      double L[3] = {b.L_x * 1e6, b.L_y * 1e6, b.L_z * 1e6};
      const char* key[3] = {"L_x", "L_y", "L_z"};
      for (int d = 0; d < 3; ++d) {
        double t = row[body][key[d]].as<double>();
        std::printf("  %s %s %s = %.4f um (Table 2: %.3f, %+.4f)\n", name, body, key[d], L[d], t,
                    L[d] - t);
        EXPECT_NEAR(L[d], t, 2e-3 + 1e-9) << name << " " << body << " " << key[d];
      }
    }
  }
}

// The same numbers are the bounding box of the particle centres of the n = 1500 systems,
// (N - 1) |l|: 39 * 1500 = 58.5 * 1000. For n = 3000 both conventions give smaller extents.
TEST(coarsegrain_Table2, EqualsTheCentreSpanOfTheN1500SystemsAndIsLargerThanTheN3000Ones) {
  for (const char* fam : {"A", "F"}) {
    Params p1000 = params_for(std::string(fam) + "1000", UnitConvention::codata);
    Params p1500 = params_for(std::string(fam) + "1500", UnitConvention::codata);
    Params p3000 = params_for(std::string(fam) + "3000", UnitConvention::codata);
    YAML::Node row = tables()["table2"][fam[0] == 'A' ? "Al2O3" : "Fe2O3"];
    for (auto [body, b1000, b1500, b3000] :
         {std::tuple<const char*, BodyLattice, BodyLattice, BodyLattice>{
              "slider", p1000.slider, p1500.slider, p3000.slider},
          std::tuple<const char*, BodyLattice, BodyLattice, BodyLattice>{
              "substrate", p1000.substrate, p1500.substrate, p3000.substrate}}) {
      EXPECT_NEAR(b1500.span_x, b1000.L_x, 1e-9 * b1000.L_x);
      EXPECT_NEAR(b1500.span_y, b1000.L_y, 1e-9 * b1000.L_y);
      EXPECT_NEAR(b1500.span_z, b1000.L_z, 1e-9 * b1000.L_z);
      for (auto [key, L1500, L3000] : {std::tuple<const char*, double, double>{"L_x", b1500.L_x, b3000.L_x},
                                       {"L_y", b1500.L_y, b3000.L_y}}) {
        double t = row[body][key].as<double>() * 1e-6;
        std::printf("  %s1500 %s %s = %.3f um, %s3000: %.3f um (Table 2: %.3f)\n", fam, body, key,
                    L1500 * 1e6, fam, L3000 * 1e6, t * 1e6);
        EXPECT_LT(L1500, t);
        EXPECT_LT(L3000, L1500);
        EXPECT_GT(L3000, 0.94 * t);  // within 1-6 % of the table
      }
    }
  }
}

TEST(coarsegrain_Lattice, VectorsSpacingAndGapFollowSection2p1) {
  Params p = params_for("A3000", UnitConvention::codata);
  EXPECT_NEAR(p.l_a[0], 3000 * 4.7589e-10, 1e-18);
  EXPECT_NEAR(p.l_b[0], 3000 * -2.37945e-10, 1e-18);
  EXPECT_NEAR(p.l_b[1], 3000 * 4.121328e-10, 1e-18);
  EXPECT_NEAR(p.l_c[2], 550 * 12.991e-10, 1e-18);
  EXPECT_EQ(p.l_a[1], 0.0);
  EXPECT_EQ(p.l_c[0], 0.0);
  // (l_a, l_b) = 120 degrees
  double cosang = (p.l_a[0] * p.l_b[0]) / (p.spacing_a * p.spacing_b);
  EXPECT_NEAR(cosang, -0.5, 1e-6);
  EXPECT_NEAR(p.spacing_a, 1.42767e-6, 1e-12);
  EXPECT_NEAR(p.spacing_c, 0.714505e-6, 1e-12);
  EXPECT_EQ(p.initial_gap, p.spacing_c);
  // The open-choices numbers: gap 0.7145 um for every Al2O3 system; spacing 0.476 / 1.428 um.
  EXPECT_NEAR(params_for("A1000", UnitConvention::codata).spacing_a, 0.476e-6, 1e-9);
  EXPECT_NEAR(params_for("A1000", UnitConvention::codata).initial_gap, 0.7145e-6, 1e-10);
}

TEST(coarsegrain_Material, ConstantsCarryTheirSources) {
  Params a = params_for("A1000", UnitConvention::codata);
  Params f = params_for("F1000", UnitConvention::codata);
  EXPECT_NEAR(a.density.value, 3970, 1e-9);
  EXPECT_NEAR(f.density.value, 5260, 1e-9);
  EXPECT_NEAR(a.shear_modulus.value, 163.4e9, 1e-3);
  EXPECT_NEAR(f.shear_modulus.value, 54e9, 1e-3);
  EXPECT_GT(a.bulk_modulus.value, 2.4e11);
  EXPECT_LT(a.bulk_modulus.value, 2.6e11);
  EXPECT_GT(f.bulk_modulus.value, 1.9e11);
  EXPECT_LT(f.bulk_modulus.value, 2.2e11);
  for (const Params* p : {&a, &f})
    for (const Quantity* q : {&p->density, &p->shear_modulus, &p->bulk_modulus, &p->K})
      EXPECT_FALSE(q->source.empty());
  EXPECT_TRUE(contains(a.bulk_modulus.source, "not in the paper"));
}
