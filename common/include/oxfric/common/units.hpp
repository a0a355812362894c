#pragma once
// Physical constants and unit factors (CODATA 2018 exact SI values where they exist).
namespace oxfric::units {

inline constexpr double avogadro = 6.02214076e23;         // 1/mol (exact)
inline constexpr double elementary_charge = 1.602176634e-19;  // C (exact)
inline constexpr double eV = 1.602176634e-19;             // J (exact)
inline constexpr double angstrom = 1e-10;                 // m
inline constexpr double amu = 1.66053906660e-27;          // kg (CODATA 2018)
inline constexpr double kcal_per_mol = 4184.0 / avogadro; // J (thermochemical kcal)
inline constexpr double kcal_per_mol_in_eV = kcal_per_mol / eV;  // 0.0433641...
// 1 eV/Å^2 expressed in N/m: 16.02176634 (the paper's Table 1 used 16.0).
inline constexpr double eV_per_A2_in_N_per_m = eV / (angstrom * angstrom);
inline constexpr double paper_eV_per_A2_in_N_per_m = 16.0;
// e^2/(4 pi eps0) in eV*Angstrom (CODATA 2018); LAMMPS 'metal' uses 14.399645.
inline constexpr double coulomb_eV_A = 14.3996454784255;
inline constexpr double g_per_cm3 = 1000.0;               // kg/m^3

}  // namespace oxfric::units
